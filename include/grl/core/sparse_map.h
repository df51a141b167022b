// An open-addressing hash map from non-negative 64-bit keys to values, for memories that are
// large in principle but sparsely used (a 2^26-entry tile-coding table of which a run touches a
// few thousand entries). Lookups do not allocate; inserts allocate only when the table doubles.
#pragma once

#include <cstdint>
#include <vector>

namespace grl {

template <class V>
class SparseMap {
 public:
  explicit SparseMap(unsigned bits = 10) { init(bits); }

  const V* find(int64_t key) const {
    size_t i = slot(key);
    while (true) {
      const int64_t k = keys_[i];
      if (k == key) return &values_[i];
      if (k < 0) return nullptr;
      i = (i + 1) & mask_;
    }
  }

  V* find(int64_t key) {
    return const_cast<V*>(static_cast<const SparseMap*>(this)->find(key));
  }

  // The value for `key`, inserting `init` if absent.
  V& insert(int64_t key, const V& init, bool* created = nullptr) {
    if ((size_ + 1) * 2 > keys_.size()) grow();
    size_t i = slot(key);
    while (true) {
      const int64_t k = keys_[i];
      if (k == key) {
        if (created) *created = false;
        return values_[i];
      }
      if (k < 0) {
        keys_[i] = key;
        values_[i] = init;
        ++size_;
        if (created) *created = true;
        return values_[i];
      }
      i = (i + 1) & mask_;
    }
  }

  size_t size() const { return size_; }
  size_t capacity() const { return keys_.size(); }
  size_t bytes() const { return keys_.size() * (sizeof(int64_t) + sizeof(V)); }
  void clear() { init(10); }

  template <class F>
  void for_each(F f) const {
    for (size_t i = 0; i < keys_.size(); ++i)
      if (keys_[i] >= 0) f(keys_[i], values_[i]);
  }

 private:
  void init(unsigned bits) {
    bits_ = bits;
    keys_.assign(size_t(1) << bits, -1);
    values_.assign(size_t(1) << bits, V());
    mask_ = keys_.size() - 1;
    size_ = 0;
  }

  size_t slot(int64_t key) const {
    return static_cast<size_t>((static_cast<uint64_t>(key) * 0x9E3779B97F4A7C15ULL) >> (64 - bits_));
  }

  void grow() {
    std::vector<int64_t> keys;
    std::vector<V> values;
    keys.swap(keys_);
    values.swap(values_);
    init(bits_ + 1);
    for (size_t i = 0; i < keys.size(); ++i)
      if (keys[i] >= 0) insert(keys[i], values[i]);
  }

  std::vector<int64_t> keys_;
  std::vector<V> values_;
  size_t mask_ = 0, size_ = 0;
  unsigned bits_ = 10;
};

}  // namespace grl
