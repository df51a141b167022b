#include "support/alloc_counter.h"

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define GRL_NO_MALLOC_COUNT 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define GRL_NO_MALLOC_COUNT 1
#endif

namespace {
thread_local bool counting = false;
thread_local size_t allocations = 0;
}  // namespace

#if !defined(GRL_NO_MALLOC_COUNT) && defined(__GLIBC__)
extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* malloc(size_t n) {
  if (counting) ++allocations;
  return __libc_malloc(n);
}
void* calloc(size_t n, size_t size) {
  if (counting) ++allocations;
  return __libc_calloc(n, size);
}
void* realloc(void* p, size_t n) {
  if (counting) ++allocations;
  return __libc_realloc(p, n);
}
}
#define GRL_MALLOC_COUNT 1
#endif

namespace grl::testing {

bool allocation_counting_available() {
#ifdef GRL_MALLOC_COUNT
  return true;
#else
  return false;
#endif
}

void start_counting_allocations() {
  allocations = 0;
  counting = true;
}

size_t stop_counting_allocations() {
  counting = false;
  return allocations;
}

}  // namespace grl::testing
