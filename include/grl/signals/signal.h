// Signals carry values between components outside the call graph (e.g. the environment's
// current state to a visualization running in another thread).
#pragma once

#include <mutex>

#include "grl/core/configurable.h"

namespace grl {

class VectorSignal : public Configurable {
 public:
  void set(const Vector& v) {
    std::lock_guard<std::mutex> lock(mutex_);
    value_ = v;
    ++version_;
  }
  Vector get() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return value_;
  }
  // Copies into `out` without allocating when the size is unchanged.
  void get(Vector* out) const {
    std::lock_guard<std::mutex> lock(mutex_);
    *out = value_;
  }
  uint64_t version() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return version_;
  }
  void clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    value_.resize(0);
    ++version_;
  }

 private:
  mutable std::mutex mutex_;
  Vector value_;
  uint64_t version_ = 0;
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
