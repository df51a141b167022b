// Signals carry values between components outside the call graph (e.g. the environment's
// current state to a visualization running in another thread). Writing a value of unchanged size
// is wait-free (a sequence lock over relaxed atomics), so publishing every step is cheap; readers
// retry if they overlap a write.
#pragma once

#include <atomic>
#include <cstring>
#include <memory>
#include <mutex>

#include "grl/core/configurable.h"

namespace grl {

class VectorSignal : public Configurable {
 public:
  void set(const Vector& v) {
    const size_t n = static_cast<size_t>(v.size());
    if (n != size_.load(std::memory_order_relaxed)) {
      std::lock_guard<std::mutex> lock(mutex_);
      begin_write();
      data_ = std::make_unique<std::atomic<uint64_t>[]>(n);
      size_.store(n, std::memory_order_relaxed);
      store(v, n);
      end_write();
      return;
    }
    begin_write();
    store(v, n);
    end_write();
  }

  Vector get() const {
    Vector out;
    get(&out);
    return out;
  }

  // Copies into `out` without allocating when the size is unchanged.
  void get(Vector* out) const {
    std::lock_guard<std::mutex> lock(mutex_);  // excludes resizes, not ordinary writes
    while (true) {
      const uint64_t before = sequence_.load(std::memory_order_acquire);
      if (before & 1) continue;
      const size_t n = size_.load(std::memory_order_relaxed);
      if (static_cast<size_t>(out->size()) != n) out->resize(static_cast<Eigen::Index>(n));
      for (size_t i = 0; i < n; ++i) {
        const uint64_t bits = data_[i].load(std::memory_order_relaxed);
        std::memcpy(out->data() + i, &bits, sizeof(bits));
      }
      std::atomic_thread_fence(std::memory_order_acquire);
      if (sequence_.load(std::memory_order_relaxed) == before) return;
    }
  }

  // Number of writes so far (changes whenever the value is set).
  uint64_t version() const { return sequence_.load(std::memory_order_acquire) / 2; }
  void clear() { set(Vector()); }

 private:
  void begin_write() {
    sequence_.store(sequence_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
    std::atomic_thread_fence(std::memory_order_release);
  }
  void end_write() { sequence_.store(sequence_.load(std::memory_order_relaxed) + 1, std::memory_order_release); }
  void store(const Vector& v, size_t n) {
    for (size_t i = 0; i < n; ++i) {
      uint64_t bits;
      std::memcpy(&bits, v.data() + i, sizeof(bits));
      data_[i].store(bits, std::memory_order_relaxed);
    }
  }

  mutable std::mutex mutex_;
  std::unique_ptr<std::atomic<uint64_t>[]> data_;
  std::atomic<size_t> size_{0};
  std::atomic<uint64_t> sequence_{0};
};

class MatrixSignal : public Configurable {
 public:
  void set(const Matrix& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    value_ = m;
    ++version_;
  }
  Matrix get() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return value_;
  }
  uint64_t version() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return version_;
  }

 private:
  mutable std::mutex mutex_;
  Matrix value_;
  uint64_t version_ = 0;
};

}  // namespace grl
