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
    // Every owner record is the record of a valid index of a binary entry. When there are few
    // records, sweeping the clusters of those indices is cheaper than resetting the whole table
    // (with lambda = 0 the trace is cleared at every step, and holds one entry).
    if (replacing_ && owners_.sparse()) {
      for (size_t k = 0; k < count_; ++k) {
        const TraceEntry& e = at(k);
        const Projection& q = e.projection;
        if (!q.binary() || e.valid == 0) continue;
        for (int64_t idx : q.indices)
          if (idx != Projection::kInvalid) owners_.sweep(idx);
      }
      owners_.forget_all();
    } else {
      owners_.clear();
    }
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
  class OwnerTable {
   public:
    struct Record {
      int64_t key;
      uint32_t slot, pos;
    };

    void clear() {
      if (size_ == 0) return;
      for (Record& r : records_) r.key = Projection::kInvalid;
      size_ = 0;
    }

    // At most one record in 16 is in use.
    bool sparse() const { return !records_.empty() && size_ * 16 <= records_.size(); }

    // Empties the run of records from key's home to the next empty record. Once this has been
    // done for the keys of all records, every record is empty (a record lies in the run that
    // starts at its key's home, and an earlier sweep that emptied part of that run started
    // inside it and so emptied the rest of it too); then call forget_all().
    void sweep(int64_t key) {
      for (size_t i = home(key); records_[i].key != Projection::kInvalid; i = (i + 1) & mask_)
        records_[i].key = Projection::kInvalid;
    }
    void forget_all() { size_ = 0; }

    Record* find(int64_t key) {
      if (records_.empty()) return nullptr;
      for (size_t i = home(key);; i = (i + 1) & mask_) {
        Record& r = records_[i];
        if (r.key == key) return &r;
        if (r.key == Projection::kInvalid) return nullptr;
      }
    }

    // Makes room for n more records.
    void reserve(size_t n) {
      while ((size_ + n) * kLoad > records_.size()) grow();
    }

    // The record of `key`, or the empty record where it would be inserted (key kInvalid; fill
    // it with occupy() or leave it empty); call reserve() first. The table is at most a
    // quarter full (and has at least 1024 records, 16 KB), so that most probes end at the
    // first record.
    Record* probe(int64_t key) {
      for (size_t i = home(key);; i = (i + 1) & mask_) {
        Record& r = records_[i];
        if (r.key == key || r.key == Projection::kInvalid) return &r;
      }
    }

    void occupy(Record* r, int64_t key, uint32_t slot, uint32_t pos) {
      *r = {key, slot, pos};
      ++size_;
    }

    // Inserts a key that is not in the table.
    void insert(int64_t key, uint32_t slot, uint32_t pos) {
      reserve(1);
      occupy(probe(key), key, slot, pos);
    }

    // Removes a record found by find() (linear probing: later records of the cluster move up).
    void erase(Record* r) {
      size_t i = static_cast<size_t>(r - records_.data());
      for (size_t j = (i + 1) & mask_;; j = (j + 1) & mask_) {
        const Record& next = records_[j];
        if (next.key == Projection::kInvalid) break;
        const size_t h = home(next.key);
        // `next` may fill the hole at i if its home is not cyclically within (i, j].
        const bool stays = i <= j ? (i < h && h <= j) : (i < h || h <= j);
        if (!stays) {
          records_[i] = next;
          i = j;
        }
      }
      records_[i].key = Projection::kInvalid;
      --size_;
    }

   private:
    static constexpr size_t kLoad = 4;  // at most a quarter full, as SparseMap

    size_t home(int64_t key) const {
      return static_cast<size_t>((static_cast<uint64_t>(key) * 0x9E3779B97F4A7C15ULL) >> 40) & mask_;
    }

    void grow() {
      std::vector<Record> old;
      old.swap(records_);
      records_.assign(std::max<size_t>(1024, old.size() * 2), Record{Projection::kInvalid, 0, 0});
      mask_ = records_.size() - 1;
      size_ = 0;
      for (const Record& r : old)
        if (r.key != Projection::kInvalid) insert(r.key, r.slot, r.pos);
    }

    std::vector<Record> records_;
    size_t mask_ = 0, size_ = 0;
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
    head_ = 0;
    // The slots moved: record the owners again.
    owners_.clear();
    if (!replacing_) return;
    for (size_t k = 0; k < count_; ++k) {
      const Projection& q = ring_[k].projection;
      if (!q.binary()) continue;
      for (size_t j = 0; j < q.indices.size(); ++j) {
        const int64_t idx = q.indices[j];
        if (idx != Projection::kInvalid && owners_.find(idx) == nullptr)
          owners_.insert(idx, static_cast<uint32_t>(k), static_cast<uint32_t>(j));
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
    owners_.reserve(n);
    size_t valid = 0;
    for (size_t j = 0; j < n; ++j) {
      const int64_t idx = indices[j];
      if (idx == Projection::kInvalid) continue;
      ++valid;
      OwnerTable::Record* r = owners_.probe(idx);
      if (r->key == Projection::kInvalid) {
        if (own) owners_.occupy(r, idx, static_cast<uint32_t>(s), static_cast<uint32_t>(j));
        continue;
      }
      if (r->slot == s) {  // a repeat within the new projection
        duplicates_[s] = true;
        continue;
      }
      invalidate(r->slot, r->pos, idx);
      if (own) {
        r->slot = static_cast<uint32_t>(s);
        r->pos = static_cast<uint32_t>(j);
      } else {
        owners_.erase(r);
      }
    }
    return valid;
  }

  // Removes index idx (at position pos, and at its repeats) from the binary entry at slot s.
  void invalidate(size_t s, size_t pos, int64_t idx) {
    std::vector<int64_t>& old = ring_[s].projection.indices;
    old[pos] = Projection::kInvalid;
    --ring_[s].valid;
    if (!duplicates_[s]) return;
    for (int64_t& k : old) {
      if (k == idx) {
        k = Projection::kInvalid;
        --ring_[s].valid;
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
    if (replacing_ && q.binary() && ring_[s].valid != 0) {
      for (int64_t idx : q.indices) {
        if (idx == Projection::kInvalid) continue;
        OwnerTable::Record* r = owners_.find(idx);
        if (r != nullptr && r->slot == s) owners_.erase(r);
      }
    }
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
