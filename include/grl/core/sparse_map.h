// An open-addressing hash map from non-negative 64-bit keys to values, for memories that are
// large in principle but sparsely used (a 2^26-entry tile-coding table of which a run touches a
// few thousand entries). Keys and values share a slot (one cache line per lookup). Lookups do
// not allocate; inserts allocate only when the table doubles.
#pragma once

#include <atomic>
#include <cstddef>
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
      const Slot& s = slots_[i];
      if (s.key == key) return &s.value;
      if (s.key < 0) return nullptr;
      i = (i + 1) & mask_;
    }
  }

  V* find(int64_t key) { return const_cast<V*>(static_cast<const SparseMap*>(this)->find(key)); }

  // The value for `key`, inserting `init` if absent.
  V& insert(int64_t key, const V& init, bool* created = nullptr) {
    return insert_with(key, [&] { return init; }, created);
  }

  // The value for `key`, inserting make() if absent (make is only called for new keys).
  template <class Make>
  V& insert_with(int64_t key, Make make, bool* created = nullptr) {
    size_t i = slot(key);
    if (slots_[i].key == key) [[likely]] {
      if (created) *created = false;
      return slots_[i].value;
    }
    while (true) {
      Slot& s = slots_[i];
      if (s.key == key) {
        if (created) *created = false;
        return s.value;
      }
      if (s.key < 0) break;
      i = (i + 1) & mask_;
    }
    if (too_full(1)) {
      grow();
      return insert_with(key, make, created);
    }
    slots_[i].key = key;
    slots_[i].value = make();
    ++size_;
    if (created) *created = true;
    return slots_[i].value;
  }

  // Sum of the values at `keys`; absent keys contribute init(key). Keys of -1 (removed) are
  // skipped. A key outside [0, limit) other than -1 is skipped too and reported through
  // *out_of_range (initialise it to -1; it receives the first such key), so that callers check
  // the range in the same pass as the lookup.
  template <class Init>
  V sum(const int64_t* keys, size_t n, Init init, uint64_t limit = UINT64_MAX >> 1,
        int64_t* out_of_range = nullptr) const {
    const char* bytes = reinterpret_cast<const char*>(slots_.data());
    const unsigned shift = shift_ - kSlotBits;
    V total = V();
    for (size_t j = 0; j < n; ++j) {
      const int64_t key = keys[j];
      // Negative keys are above every limit as unsigned numbers: one comparison checks both.
      if (static_cast<uint64_t>(key) >= limit) [[unlikely]] {
        note_out_of_range(key, out_of_range);
        continue;
      }
      const size_t offset = home_offset(key, shift);
      const Slot& home = *reinterpret_cast<const Slot*>(bytes + offset);
      if (home.key == key) [[likely]] {  // the table is at most an eighth full
        total += home.value;
        continue;
      }
      total += probe_value(key, offset >> kSlotBits, init);
    }
    return total;
  }

  // Whether limit is a power of two and all n keys are in [0, limit): one check of the keys'
  // OR, which is below such a limit exactly when every key is (negative keys have the top bit
  // set). Callers use it to skip the check per key; false leaves them the per-key path.
  static bool all_below_power_of_two(const int64_t* keys, size_t n, uint64_t limit) {
    uint64_t any = 0;
    for (size_t j = 0; j < n; ++j) any |= static_cast<uint64_t>(keys[j]);
    return (limit & (limit - 1)) == 0 && any < limit;
  }

  // The sums of N arrays of m keys, totals[k] as sum(keys[k], m, init, limit, out_of_range)
  // gives it (each in its own key order), in one pass that interleaves the N lookups of each
  // position, without a check per key when all_below_power_of_two() holds for every array.
  // Otherwise it is N calls of sum().
  template <size_t N, class Init>
  void sums(const int64_t* const* keys, size_t m, Init init, uint64_t limit, int64_t* out_of_range,
            V* totals) const {
    bool checked = true;
    for (size_t k = 0; k < N; ++k) checked = checked && all_below_power_of_two(keys[k], m, limit);
    if (!checked) [[unlikely]] {
      for (size_t k = 0; k < N; ++k) totals[k] = sum(keys[k], m, init, limit, out_of_range);
      return;
    }
    const char* bytes = reinterpret_cast<const char*>(slots_.data());
    const unsigned shift = shift_ - kSlotBits;
    V t[N];
    for (size_t k = 0; k < N; ++k) t[k] = V();
    for (size_t j = 0; j < m; ++j) {
#pragma GCC unroll 4
      for (size_t k = 0; k < N; ++k) {
        const int64_t key = keys[k][j];
        const size_t offset = home_offset(key, shift);
        const Slot& home = *reinterpret_cast<const Slot*>(bytes + offset);
        if (home.key == key) [[likely]]
          t[k] += home.value;
        else
          t[k] += probe_value(key, offset >> kSlotBits, init);
      }
    }
    for (size_t k = 0; k < N; ++k) totals[k] = t[k];
  }

  // Adds `delta` to the values at `keys` (negative keys are skipped), inserting init(key) first
  // for absent keys.
  template <class Init>
  void add(const int64_t* keys, size_t n, V delta, Init init) {
    for (size_t j = 0; j < n; ++j) {
      const int64_t key = keys[j];
      if (key < 0) continue;
      insert_with(key, [&] { return init(key); }) += delta;
    }
  }

  // Positions, for callers that update the same keys many times: a position stays valid while
  // epoch() is unchanged (it changes whenever the table is rebuilt, and no two tables share an
  // epoch). A position counts in units of V from the start of the slots, so that a value is
  // found from its position with one scaled address (add_at() is the hot loop of a trace update).
  uint64_t epoch() const { return epoch_; }
  // Makes room for `n` more keys, so that the next n locate() calls do not rebuild the table.
  void reserve(size_t n) {
    while (too_full(n)) grow();
  }
  // The position of `key`'s value, inserting make() if absent; call reserve() first.
  template <class Make>
  size_t locate(int64_t key, Make make) {
    size_t i = slot(key);
    if (slots_[i].key == key) [[likely]] return position(i);
    while (true) {
      Slot& s = slots_[i];
      if (s.key == key) return position(i);
      if (s.key < 0) break;
      i = (i + 1) & mask_;
    }
    slots_[i].key = key;
    slots_[i].value = make();
    ++size_;
    return position(i);
  }
  V& value_at(size_t position) { return *at(position); }
  // positions[j] = locate(keys[j], make(keys[j])) for n non-negative keys (call reserve(n)
  // first), returning the sum of their values in key order, as value_at() would give them.
  template <class Make>
  V locate_all(const int64_t* keys, size_t n, uint32_t* positions, Make make) {
    char* bytes = reinterpret_cast<char*>(slots_.data());
    const unsigned shift = shift_ - kSlotBits;
    V total = V();
    for (size_t j = 0; j < n; ++j) {
      const int64_t key = keys[j];
      const size_t offset = home_offset(key, shift);
      Slot* s = reinterpret_cast<Slot*>(bytes + offset);
      if (s->key != key) [[unlikely]] {
        const size_t p = locate(key, [&] { return make(key); });
        positions[j] = static_cast<uint32_t>(p);
        total += *at(p);
        continue;
      }
      positions[j] = static_cast<uint32_t>(position(offset >> kSlotBits));
      total += s->value;
    }
    return total;
  }
  // kSinks positions that belong to no key, sink(0) to sink(kSinks - 1), sink_step() apart:
  // callers that keep positions point the ones they must leave alone there, so that a loop over
  // positions needs no branch (adding to a sink changes nothing that is read). Like the other
  // positions they stay valid while epoch() is unchanged.
  static constexpr size_t kSinks = 16;
  size_t sink(size_t j = 0) const { return position(mask_ + 1 + j); }
  static constexpr size_t sink_step() { return kStep; }
  // One past the largest position (the last sink's).
  size_t position_end() const { return sink(kSinks - 1) + 1; }
  // Adds `delta` at n positions from locate() or sink().
  void add_at(const uint32_t* positions, size_t n, V delta) {
#pragma GCC unroll 4
    for (size_t j = 0; j < n; ++j) *at(positions[j]) += delta;
  }

  size_t size() const { return size_; }
  size_t capacity() const { return mask_ + 1; }
  size_t bytes() const { return slots_.size() * sizeof(Slot); }
  void clear() { init(10); }

  template <class F>
  void for_each(F f) const {
    for (size_t i = 0; i <= mask_; ++i)
      if (slots_[i].key >= 0) f(slots_[i].key, slots_[i].value);
  }

 private:
  static constexpr uint64_t kGolden = 0x9E3779B97F4A7C15ULL;
  // The table doubles before it is more than an eighth full: most lookups then end at their
  // first slot, so the probe loop's branches are predictable (a quarter full costs
  // sarsa_tc.yaml 3% more time and 17% more mispredicted branches; docs/performance.md, tenth
  // round). From kLargeSlots slots (16 MB of 16-byte slots) on, a table far larger than the
  // caches, it doubles before it is more than a quarter full instead, so that a memory touched
  // by millions of features costs 64-128 bytes per feature rather than 128-256.
  static constexpr size_t kLargeSlots = size_t(1) << 20;
  bool too_full(size_t more) const {
    return (size_ + more) * (capacity() < kLargeSlots ? 8 : 4) > capacity();
  }
  struct Slot {
    int64_t key = -1;
    V value = V();
  };
  // Slots are 2^kSlotBits bytes (V = double or int64_t), so that a slot's byte offset comes from
  // the hash with one shift less and a mask.
  static constexpr unsigned kSlotBits = 4;
  static constexpr size_t kSlotMask = (size_t(1) << kSlotBits) - 1;
  // Positions: slot i's value is kStep * i + kOffset units of V from the start of the slots.
  static constexpr size_t kStep = sizeof(Slot) / sizeof(V), kOffset = sizeof(int64_t) / sizeof(V);
  static size_t position(size_t slot) { return kStep * slot + kOffset; }
  V* at(size_t position) {
    static_assert(sizeof(Slot) % sizeof(V) == 0 && sizeof(int64_t) % sizeof(V) == 0 &&
                      offsetof(Slot, value) == sizeof(int64_t),
                  "positions count whole values");
    return reinterpret_cast<V*>(reinterpret_cast<char*>(slots_.data()) + position * sizeof(V));
  }

  void init(unsigned bits) {
    bits_ = bits;
    shift_ = 64 - bits;
    slots_.assign((size_t(1) << bits) + kSinks, Slot());
    mask_ = (size_t(1) << bits) - 1;
    size_ = 0;
    epoch_ = next_epoch();
  }

  static uint64_t next_epoch() {
    static std::atomic<uint64_t> counter{0};
    return counter.fetch_add(1, std::memory_order_relaxed) + 1;
  }

  // The value of non-negative `key`, probing from slot i (its home), or init(key) when absent.
  template <class Init>
  V probe_value(int64_t key, size_t i, Init init) const {
    while (true) {
      const Slot& s = slots_[i];
      if (s.key == key) return s.value;
      if (s.key < 0) return init(key);
      i = (i + 1) & mask_;
    }
  }

  static void note_out_of_range(int64_t key, int64_t* out_of_range) {
    if (key != -1 && out_of_range != nullptr && *out_of_range == -1) *out_of_range = key;
  }

  // The byte offset of key's home slot, slot(key) << kSlotBits, with shift = shift_ - kSlotBits:
  // the hash shifted one step less, and masked.
  static size_t home_offset(int64_t key, unsigned shift) {
    static_assert(sizeof(Slot) == (size_t(1) << kSlotBits), "slots of 2^kSlotBits bytes");
    return static_cast<size_t>((static_cast<uint64_t>(key) * kGolden) >> shift) & ~kSlotMask;
  }

  size_t slot(int64_t key) const {
    return static_cast<size_t>((static_cast<uint64_t>(key) * kGolden) >> shift_);
  }

  void grow() {
    std::vector<Slot> old;
    old.swap(slots_);
    init(bits_ + 1);
    for (size_t i = 0; i + kSinks < old.size(); ++i)
      if (old[i].key >= 0) insert(old[i].key, old[i].value);
  }

  std::vector<Slot> slots_;
  size_t mask_ = 0, size_ = 0;
  unsigned bits_ = 10, shift_ = 54;
  uint64_t epoch_ = 0;
};

}  // namespace grl
