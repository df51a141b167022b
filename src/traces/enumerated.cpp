// trace/enumerated/{replacing, accumulating} (algorithm facts B.3): a queue of projections; the
// weight of an entry is the product of the decays added after it. Entries whose weight falls
// below a threshold are dropped, so the queue stays short (9 entries at gamma*lambda = 0.63).
#include <algorithm>
#include <numeric>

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
    for (size_t k = 0; k < count_; ++k) {
      TraceEntry& e = at(k);
      e.weight *= decay;
      if (replacing_ && p.kind == Projection::Kind::kIndex && e.projection.kind == Projection::Kind::kIndex)
        remove_shared(&e.projection);
    }
    if (count_ == ring_.size()) grow();
    TraceEntry& entry = at(count_);
    if (replacing_ && p.kind == Projection::Kind::kIndex) {
      entry.projection.kind = Projection::Kind::kIndex;
      entry.projection.indices = sorted_indices_;
      entry.projection.weights = sorted_weights_;
      entry.projection.dense.resize(0);
    } else {
      entry.projection.kind = p.kind;
      entry.projection.indices = p.indices;
      entry.projection.weights = p.weights;
      if (p.kind == Projection::Kind::kDense) entry.projection.dense = p.dense;
    }
    entry.weight = 1.0;
    entry.decay = decay;
    ++count_;
    total_decay_ *= decay;
    while (total_decay_ < threshold_ && count_ > 1) {
      total_decay_ /= at(0).decay;
      head_ = (head_ + 1) % ring_.size();
      --count_;
    }
  }

  void clear() override {
    head_ = 0;
    count_ = 0;
    total_decay_ = 1.0;
  }

  size_t size() const override { return count_; }
  const TraceEntry& entry(size_t i) const override { return ring_[(head_ + i) % ring_.size()]; }

 private:
  TraceEntry& at(size_t i) { return ring_[(head_ + i) % ring_.size()]; }

  void grow() {
    std::vector<TraceEntry> bigger(std::max<size_t>(8, ring_.size() * 2));
    for (size_t k = 0; k < count_; ++k) bigger[k] = std::move(at(k));
    ring_.swap(bigger);
    head_ = 0;
  }

  // The incoming indices in ascending order (with their weights), for merging.
  void sort_incoming(const Projection& p) {
    const size_t n = p.indices.size();
    order_.resize(n);
    std::iota(order_.begin(), order_.end(), size_t(0));
    std::sort(order_.begin(), order_.end(), [&](size_t a, size_t b) { return p.indices[a] < p.indices[b]; });
    sorted_indices_.resize(n);
    sorted_weights_.resize(p.weights.size());
    for (size_t k = 0; k < n; ++k) {
      sorted_indices_[k] = p.indices[order_[k]];
      if (!p.weights.empty()) sorted_weights_[k] = p.weights[order_[k]];
    }
  }

  // Replacing traces: a feature's eligibility comes only from its most recent visit, so older
  // entries lose the indices the new projection shares with them. Both lists are sorted
  // (invalidated entries are skipped).
  void remove_shared(Projection* old) const {
    auto& idx = old->indices;
    size_t a = 0, b = 0;
    while (a < idx.size() && b < sorted_indices_.size()) {
      if (idx[a] == Projection::kInvalid) {
        ++a;
        continue;
      }
      if (sorted_indices_[b] == Projection::kInvalid || sorted_indices_[b] < idx[a]) {
        ++b;
      } else if (idx[a] < sorted_indices_[b]) {
        ++a;
      } else {
        idx[a] = Projection::kInvalid;
        ++a;
      }
    }
  }

  bool replacing_;
  double threshold_;
  std::vector<TraceEntry> ring_;
  size_t head_ = 0, count_ = 0;
  double total_decay_ = 1.0;
  std::vector<size_t> order_;
  std::vector<int64_t> sorted_indices_;
  std::vector<double> sorted_weights_;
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
