// Counts heap allocations made by the calling thread, for tests that hot paths do not allocate.
// malloc/calloc/realloc are interposed in the test executable (operator new and Eigen both go
// through malloc). Sanitizer builds intercept malloc themselves: counting is unavailable there.
#pragma once

#include <cstddef>

namespace grl::testing {

bool allocation_counting_available();
void start_counting_allocations();
// Stops counting and returns the number of allocations since start.
size_t stop_counting_allocations();

// Allocations made by f on its third call (the first two warm the buffers).
template <class F>
size_t allocations_of(F f) {
  f();
  f();
  start_counting_allocations();
  f();
  return stop_counting_allocations();
}

}  // namespace grl::testing
