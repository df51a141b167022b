// trace/enumerated/{replacing, accumulating} (algorithm facts B.3): a queue of projections; the
// weight of an entry is the product of the decays added after it. Entries whose weight falls
// below a threshold are dropped, so the queue stays short (9 entries at gamma*lambda = 0.63).
#include <algorithm>
#include <cstdint>

#include "grl/traces/trace.h"

namespace grl {
namespace {

class EnumeratedTrace : public Trace {
 public:
  explicit EnumeratedTrace(bool replacing) : replacing_(replacing), threshold_(replacing ? 0.01 : 0.0001) {}

  void reconfigure(const Configuration& config) override {
    if (config.get<std::string>("action", "") == "reset") clear();
  }

  void add(const Projection& p, double decay) override {
    if (decay < threshold_) clear();
    const bool remove = replacing_ && p.kind == Projection::Kind::kIndex;
    // Weighted entries are searched for the incoming indices; binary entries are found through
    // the owner table instead.
    const bool scan = remove && weighted_ > 0;
    if (scan) sort_incoming(p);
    const size_t mask = ring_.size() - 1;
    for (size_t k = 0; k < count_; ++k) {
      const size_t s = (head_ + k) & mask;
      TraceEntry& e = ring_[s];
      e.weight *= decay;
      // An entry whose indices were all replaced already has nothing left to remove.
      if (scan && weighted(e.projection) && e.valid != 0) e.valid = remove_shared(&e);
    }
    if (count_ == ring_.size()) grow();
    const size_t s = (head_ + count_) & (ring_.size() - 1);
    TraceEntry& entry = ring_[s];
    entry.projection.assign(p);
    entry.forget_cells();
    entry.weight = 1.0;
    entry.decay = decay;
    duplicates_[s] = false;
    serials_[s] = next_serial_++;
    if (weighted(p)) ++weighted_;
    // replace_binary counts the valid indices on its way.
    entry.valid = remove ? replace_binary(s) : valid_indices(p);
    ++count_;
    total_decay_ *= decay;
    while (total_decay_ < threshold_ && count_ > 1) {
      const double head_decay = at(0).decay;
      drop_head();
      // The head can have decay 0 (the entry added by a clearing add with decay 0); dividing
      // by it would make the product NaN, and no entry would be dropped again.
      total_decay_ = head_decay > 0 ? total_decay_ / head_decay : remaining_decay();
    }
  }

  void clear() override {
    owners_.clear(next_serial_);  // takes no time (see OwnerTable)
    head_ = 0;
    count_ = 0;
    total_decay_ = 1.0;
    weighted_ = 0;
  }

  size_t size() const override { return count_; }
  const TraceEntry& entry(size_t i) const override { return ring_[(head_ + i) & (ring_.size() - 1)]; }

  Runs runs() const override {
    Runs r;
    if (count_ == 0) return r;
    const size_t tail = std::min(count_, ring_.size() - head_);
    r.first = ring_.data() + head_;
    r.first_size = tail;
    r.second = ring_.data();
    r.second_size = count_ - tail;
    return r;
  }

 private:
  // Replacing traces keep, for every valid index of a binary entry, where it is (ring slot and
  // position), so that a new projection finds the older occurrences of its indices with one
  // lookup each instead of a search through every entry. A valid index is in at most one entry
  // (the newest that holds it), apart from repeats within one projection.
  //
  // Every entry gets a serial number when it joins (serials_, per ring slot; 0 once it has left),
  // and a record names the serial of the entry it points into. A record is
  // - empty when its serial is below the table's floor: clear() raises the floor, so emptying
  //   the table takes no time (with lambda = 0 the trace is cleared at every step);
  // - live when its entry still has that serial;
  // - otherwise a tombstone: its entry has left the trace (an entry leaving costs one store, not
  //   one erase per index), or a weighted entry took its index (bury()). A tombstone keeps its cluster together for probing, and is taken
  //   over by its own key. When the table is full, rebuild_owners() records the live entries
  //   again above a new floor.
  class OwnerTable {
   public:
    struct Record {
      int64_t key;
      uint32_t slot, pos;
      uint64_t serial;
    };
    // Empties the table; the next records need serials of at least `floor`.
    void clear(uint64_t floor) {
      floor_ = floor;
      size_ = 0;
    }

    bool empty(const Record& r) const { return r.serial < floor_; }

    // Whether n more records fit (the table is at most an eighth full, tombstones included).
    bool room(size_t n) const { return (size_ + n) * kLoad <= records_.size(); }

    // An empty table of at least `capacity` records (a power of two, at least 1024: 24 KB); it
    // never shrinks, so that a trace in use does not allocate again.
    void reset(size_t capacity, uint64_t floor) {
      size_t c = 1024;
      while (c < capacity) c *= 2;
      if (c > records_.size()) {
        records_.assign(c, Record{Projection::kInvalid, 0, 0, 0});
        mask_ = c - 1;
      }
      clear(floor);
    }

    // The record of `key`, or the empty record where it would be inserted (fill it with
    // occupy() or leave it empty); room() must hold for it. Most probes end at the first record.
    Record* probe(int64_t key) {
      for (size_t i = home(key);; i = (i + 1) & mask_) {
        Record& r = records_[i];
        if (empty(r) || r.key == key) return &r;
      }
    }

    void occupy(Record* r, int64_t key, uint32_t slot, uint32_t pos, uint64_t serial) {
      *r = {key, slot, pos, serial};
      ++size_;
    }

    // Makes a record a tombstone: `nowhere` is a slot whose serial is always 0. (Its serial is
    // the floor, so that the next clear() empties it.)
    void bury(Record* r, uint32_t nowhere) {
      r->slot = nowhere;
      r->serial = floor_;
    }

   private:
    static constexpr size_t kLoad = 8;  // at most an eighth full, as SparseMap

    size_t home(int64_t key) const {
      return static_cast<size_t>((static_cast<uint64_t>(key) * 0x9E3779B97F4A7C15ULL) >> 40) & mask_;
    }

    std::vector<Record> records_;
    size_t mask_ = 0, size_ = 0;
    uint64_t floor_ = 1;
  };

  // The ring's size is always a power of two (8, 16, ...), so positions wrap with a mask.
  TraceEntry& at(size_t i) { return ring_[(head_ + i) & (ring_.size() - 1)]; }

  static bool weighted(const Projection& p) { return p.kind == Projection::Kind::kIndex && !p.weights.empty(); }

  void grow() {
    const size_t size = std::max<size_t>(8, ring_.size() * 2);
    std::vector<TraceEntry> bigger(size);
    std::vector<char> duplicates(size, 0);
    for (size_t k = 0; k < count_; ++k) {
      const size_t s = ring_.empty() ? 0 : (head_ + k) & (ring_.size() - 1);
      bigger[k] = std::move(ring_[s]);
      duplicates[k] = duplicates_[s];
    }
    ring_.swap(bigger);
    duplicates_.swap(duplicates);
    serials_.assign(size + 1, 0);  // and serials_[size], always 0 (OwnerTable::bury)
    head_ = 0;
    // The slots moved: record the owners again.
    rebuild_owners(0);
  }

  // Records the valid indices of the binary entries again, in a table with room for `more`
  // records besides, sized for many steps of tombstones: every entry gets a new serial above
  // the new floor, so every older record is empty.
  void rebuild_owners(size_t more) {
    if (!replacing_) return;  // accumulating traces keep no owners
    size_t live = 0;
    for (size_t k = 0; k < count_; ++k) {
      const TraceEntry& e = at(k);
      if (e.projection.binary()) live += e.valid;
    }
    // 32 records per live index, at most an eighth full: three times as many tombstones as live
    // records fit before the next rebuild (16 records a quarter full gave the same room and
    // 5% more mispredicted branches per learning step in sarsa_tc.yaml).
    owners_.reset(32 * (live + more), next_serial_);
    for (size_t k = 0; k < count_; ++k) {
      const size_t s = (head_ + k) & (ring_.size() - 1);
      serials_[s] = next_serial_++;
      const Projection& q = ring_[s].projection;
      if (!q.binary()) continue;
      for (size_t j = 0; j < q.indices.size(); ++j) {
        const int64_t idx = q.indices[j];
        if (idx == Projection::kInvalid) continue;
        OwnerTable::Record* r = owners_.probe(idx);
        if (owners_.empty(*r))
          owners_.occupy(r, idx, static_cast<uint32_t>(s), static_cast<uint32_t>(j), serials_[s]);
      }
    }
  }

  // The new entry at slot s (a binary or weighted index projection) replaces its indices in the
  // older binary entries; a binary new entry becomes their owner. Returns the number of valid
  // indices of the new entry.
  size_t replace_binary(size_t s) {
    TraceEntry& entry = ring_[s];
    const bool own = entry.projection.weights.empty();
    // Read through locals: the stores below (duplicates_ holds chars) could otherwise alias the
    // vector's own pointers, and the compiler would reload them at every index.
    const int64_t* indices = entry.projection.indices.data();
    const size_t n = entry.projection.indices.size();
    if (!owners_.room(n)) {
      rebuild_owners(n);
      serials_[s] = next_serial_++;  // above the new floor, as the older entries' serials
    }
    const uint64_t serial = serials_[s];
    const uint64_t* serials = serials_.data();
    size_t valid = 0;
    for (size_t j = 0; j < n; ++j) {
      const int64_t idx = indices[j];
      if (idx == Projection::kInvalid) continue;
      ++valid;
      OwnerTable::Record* r = owners_.probe(idx);
      if (owners_.empty(*r)) {
        if (own) owners_.occupy(r, idx, static_cast<uint32_t>(s), static_cast<uint32_t>(j), serial);
        continue;
      }
      if (serials[r->slot] == r->serial) {  // live: idx is in that entry
        if (r->slot == s) {                 // a repeat within the new projection
          duplicates_[s] = true;
          continue;
        }
        invalidate(r->slot, r->pos, idx);
      }
      if (own) {
        *r = {idx, static_cast<uint32_t>(s), static_cast<uint32_t>(j), serial};
      } else {
        owners_.bury(r, static_cast<uint32_t>(ring_.size()));
      }
    }
    return valid;
  }

  // Removes index idx (at position pos, and at its repeats) from the binary entry at slot s.
  void invalidate(size_t s, size_t pos, int64_t idx) {
    TraceEntry& e = ring_[s];
    std::vector<int64_t>& old = e.projection.indices;
    old[pos] = Projection::kInvalid;
    e.removed(pos);
    --e.valid;
    if (!duplicates_[s]) return;
    for (size_t j = 0; j < old.size(); ++j) {
      if (old[j] == idx) {
        old[j] = Projection::kInvalid;
        e.removed(j);
        --e.valid;
      }
    }
  }

  // Product of the decays of the entries in the queue.
  double remaining_decay() {
    double product = 1.0;
    for (size_t k = 0; k < count_; ++k) product *= at(k).decay;
    return product;
  }

  void drop_head() {
    const size_t s = head_;
    const Projection& q = ring_[s].projection;
    if (weighted(q)) --weighted_;
    serials_[s] = 0;  // its owner records are tombstones now
    head_ = (head_ + 1) & (ring_.size() - 1);
    --count_;
  }

  // Number of indices a replacing trace could still remove from an entry (every feature of a
  // dense projection counts as one, so dense entries are never skipped).
  static size_t valid_indices(const Projection& p) {
    if (p.kind != Projection::Kind::kIndex) return 1;
    size_t n = 0;
    for (int64_t idx : p.indices) n += idx != Projection::kInvalid;
    return n;
  }

  // The incoming indices in a small open-addressing set, so that older weighted entries can
  // drop the indices they share with the new projection in one pass.
  void sort_incoming(const Projection& p) {
    const size_t n = p.indices.size();
    size_t cap = 16;
    while (cap < 2 * n) cap *= 2;
    set_.assign(cap, Projection::kInvalid);
    set_mask_ = cap - 1;
    for (int64_t idx : p.indices) {
      if (idx == Projection::kInvalid) continue;
      size_t s = slot(idx);
      while (set_[s] != Projection::kInvalid && set_[s] != idx) s = (s + 1) & set_mask_;
      set_[s] = idx;
    }
  }

  size_t slot(int64_t idx) const {
    return static_cast<size_t>((static_cast<uint64_t>(idx) * 0x9E3779B97F4A7C15ULL) >> 40) & set_mask_;
  }

  bool incoming(int64_t idx) const {
    size_t s = slot(idx);
    while (true) {
      const int64_t v = set_[s];
      if (v == idx) return true;
      if (v == Projection::kInvalid) return false;
      s = (s + 1) & set_mask_;
    }
  }

  // Replacing traces: a feature's eligibility comes only from its most recent visit, so older
  // entries lose the indices they share with the new projection. Representations normalise
  // weighted updates by the projection's squared norm; so that the remaining features of a
  // weighted entry keep the step they had, the entry's weight is scaled by the norm it kept.
  // Returns the number of valid indices the entry keeps.
  size_t remove_shared(TraceEntry* e) const {
    Projection& old = e->projection;
    size_t kept = 0;
    double before = 0, after = 0;
    for (size_t j = 0; j < old.indices.size(); ++j) {
      int64_t& idx = old.indices[j];
      if (idx == Projection::kInvalid) continue;
      const double w2 = old.weights[j] * old.weights[j];
      before += w2;
      if (incoming(idx)) {
        idx = Projection::kInvalid;
        e->removed(j);
      } else {
        after += w2;
        ++kept;
      }
    }
    if (after < before) e->weight *= std::max(after, 0.001) / std::max(before, 0.001);
    return kept;
  }

  bool replacing_;
  double threshold_;
  std::vector<TraceEntry> ring_;
  std::vector<char> duplicates_;   // per ring slot: the projection repeats an index
  std::vector<uint64_t> serials_;  // per ring slot: the entry's serial (OwnerTable), 0 for none;
                                   // one more element, always 0
  uint64_t next_serial_ = 1;
  size_t head_ = 0, count_ = 0;
  size_t weighted_ = 0;            // weighted index entries in the ring
  double total_decay_ = 1.0;
  std::vector<int64_t> set_;
  size_t set_mask_ = 15;
  OwnerTable owners_;
};

class ReplacingTrace : public EnumeratedTrace {
 public:
  ReplacingTrace() : EnumeratedTrace(true) {}
};

class AccumulatingTrace : public EnumeratedTrace {
 public:
  AccumulatingTrace() : EnumeratedTrace(false) {}
};

GRL_REGISTER_TYPE(ReplacingTrace, "trace/enumerated/replacing",
                  "Replacing eligibility trace using a queue of projections");
GRL_REGISTER_TYPE(AccumulatingTrace, "trace/enumerated/accumulating",
                  "Accumulating eligibility trace using a queue of projections");

}  // namespace
}  // namespace grl
