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
    if (replacing_ && p.kind == Projection::Kind::kIndex) sort_incoming(p);
    const bool remove = replacing_ && p.kind == Projection::Kind::kIndex;
    const size_t mask = ring_.size() - 1;
    for (size_t k = 0; k < count_; ++k) {
      const size_t s = (head_ + k) & mask;
      TraceEntry& e = ring_[s];
      e.weight *= decay;
      // An entry whose indices were all replaced already has nothing left to remove.
      if (remove && e.projection.kind == Projection::Kind::kIndex && live_[s] != 0)
        live_[s] = remove_shared(&e);
    }
    if (count_ == ring_.size()) grow();
    const size_t s = (head_ + count_) & (ring_.size() - 1);
    TraceEntry& entry = ring_[s];
    entry.projection.assign(p);
    entry.weight = 1.0;
    entry.decay = decay;
    live_[s] = valid_indices(p);
    ++count_;
    total_decay_ *= decay;
    while (total_decay_ < threshold_ && count_ > 1) {
      total_decay_ /= at(0).decay;
      head_ = (head_ + 1) & (ring_.size() - 1);
      --count_;
    }
  }

  void clear() override {
    head_ = 0;
    count_ = 0;
    total_decay_ = 1.0;
  }

  size_t size() const override { return count_; }
  const TraceEntry& entry(size_t i) const override { return ring_[(head_ + i) & (ring_.size() - 1)]; }

 private:
  // The ring's size is always a power of two (8, 16, ...), so positions wrap with a mask.
  TraceEntry& at(size_t i) { return ring_[(head_ + i) & (ring_.size() - 1)]; }

  void grow() {
    const size_t size = std::max<size_t>(8, ring_.size() * 2);
    std::vector<TraceEntry> bigger(size);
    std::vector<size_t> live(size, 0);
    for (size_t k = 0; k < count_; ++k) {
      const size_t s = ring_.empty() ? 0 : (head_ + k) & (ring_.size() - 1);
      bigger[k] = std::move(ring_[s]);
      live[k] = live_[s];
    }
    ring_.swap(bigger);
    live_.swap(live);
    head_ = 0;
  }

  // Number of indices a replacing trace could still remove from an entry (every feature of a
  // dense projection counts as one, so dense entries are never skipped).
  static size_t valid_indices(const Projection& p) {
    if (p.kind != Projection::Kind::kIndex) return 1;
    size_t n = 0;
    for (int64_t idx : p.indices) n += idx != Projection::kInvalid;
    return n;
  }

  // The incoming indices in a small open-addressing set, so that older entries can drop the
  // indices they share with the new projection in one pass.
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
    const bool weighted = !old.weights.empty();
    size_t kept = 0;
    if (!weighted) {
      for (int64_t& idx : old.indices) {
        if (idx == Projection::kInvalid) continue;
        if (incoming(idx)) {
          idx = Projection::kInvalid;
        } else {
          ++kept;
        }
      }
      return kept;
    }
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
  std::vector<size_t> live_;  // per ring slot: valid indices left in the entry
  size_t head_ = 0, count_ = 0;
  double total_decay_ = 1.0;
  std::vector<int64_t> set_;
  size_t set_mask_ = 15;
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
