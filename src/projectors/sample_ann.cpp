// projector/sample/ann: projects an input onto its nearest stored samples, found by approximate
// nearest-neighbour search in a k-d tree (nanoflann).
//
// The tree indexes a snapshot of the store and is rebuilt once `interval` samples have been
// stored since the last build (and on finalize). Samples stored since then are searched
// linearly when `incremental` is 1, so a sample can be found as soon as it is stored; slots
// overwritten since the build are never returned with their old position. `error_bound` is the
// relative distance error the tree search may make (0 = exact); `bucket_size` its leaf size.
//
// The projection holds the (up to) `neighbors` nearest samples with weights
// w_j = exp(-d_j^2 / h^2), h = locality * (distance of the farthest returned neighbour),
// normalized to sum to 1 (equal weights when all distances are 0), and the query input.
//
// The search does not allocate for inputs of up to 8 dimensions (the tree is instantiated for
// each fixed dimension); wider inputs use the dynamic-dimension tree, which allocates a small
// distance vector per search.
#include <algorithm>
#include <cmath>
#include <memory>

#if __has_include(<nanoflann.hpp>)
#include <nanoflann.hpp>
#define GRL_HAVE_NANOFLANN 1
#endif

#include "sample_store.h"

namespace grl {
namespace {

// Points of the tree: a row-major snapshot of the stored inputs.
struct Snapshot {
  std::vector<double> data;
  size_t dims = 1, count = 0;
  size_t kdtree_get_point_count() const { return count; }
  double kdtree_get_pt(size_t i, size_t d) const { return data[i * dims + d]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

class KdIndex {
 public:
  virtual ~KdIndex() = default;
  virtual void build() = 0;
  // Up to k nearest points of the snapshot; returns how many were found.
  virtual size_t search(const double* query, size_t k, size_t* index, double* d2) const = 0;
};

#ifdef GRL_HAVE_NANOFLANN
template <int D>
class NanoflannIndex : public KdIndex {
 public:
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Snapshot>, Snapshot, D, size_t>;
  NanoflannIndex(const Snapshot& points, size_t bucket, double eps)
      : tree_(static_cast<int>(points.dims), points,
              nanoflann::KDTreeSingleIndexAdaptorParams(bucket, nanoflann::KDTreeSingleIndexAdaptorFlags::SkipInitialBuildIndex)),
        params_(32, static_cast<float>(eps)) {}
  void build() override { tree_.buildIndex(); }
  size_t search(const double* query, size_t k, size_t* index, double* d2) const override {
    if (tree_.dataset.count == 0 || k == 0) return 0;
    nanoflann::KNNResultSet<double, size_t> result(k);
    result.init(index, d2);
    tree_.findNeighbors(result, query, params_);
    return result.size();
  }

 private:
  Tree tree_;
  nanoflann::SearchParams params_;
};

std::unique_ptr<KdIndex> make_index(const Snapshot& points, size_t bucket, double eps) {
  switch (points.dims) {
    case 1: return std::make_unique<NanoflannIndex<1>>(points, bucket, eps);
    case 2: return std::make_unique<NanoflannIndex<2>>(points, bucket, eps);
    case 3: return std::make_unique<NanoflannIndex<3>>(points, bucket, eps);
    case 4: return std::make_unique<NanoflannIndex<4>>(points, bucket, eps);
    case 5: return std::make_unique<NanoflannIndex<5>>(points, bucket, eps);
    case 6: return std::make_unique<NanoflannIndex<6>>(points, bucket, eps);
    case 7: return std::make_unique<NanoflannIndex<7>>(points, bucket, eps);
    case 8: return std::make_unique<NanoflannIndex<8>>(points, bucket, eps);
    default: return std::make_unique<NanoflannIndex<-1>>(points, bucket, eps);
  }
}
#else
// Without nanoflann: exact search by a linear scan of the snapshot.
class LinearIndex : public KdIndex {
 public:
  explicit LinearIndex(const Snapshot& points) : points_(points) {}
  void build() override {}
  size_t search(const double* query, size_t k, size_t* index, double* d2) const override {
    size_t n = 0;
    for (size_t i = 0; i < points_.count; ++i) {
      double s = 0;
      for (size_t d = 0; d < points_.dims; ++d) {
        const double e = points_.data[i * points_.dims + d] - query[d];
        s += e * e;
      }
      if (n < k) ++n;
      else if (s >= d2[n - 1]) continue;
      size_t j = n - 1;
      for (; j > 0 && d2[j - 1] > s; --j) d2[j] = d2[j - 1], index[j] = index[j - 1];
      d2[j] = s;
      index[j] = i;
    }
    return n;
  }

 private:
  const Snapshot& points_;
};
std::unique_ptr<KdIndex> make_index(const Snapshot& points, size_t, double) {
  return std::make_unique<LinearIndex>(points);
}
#endif

class AnnSampleProjector : public SampleStoreProjector {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    SampleStoreProjector::request(role, config);
    config->push_back(CRP::Int("neighbors", "Number of neighbors to return", 20).range(1, 100000));
    config->push_back(CRP::Double("locality", "Locality of weighing function", 1.0).range(1e-9, 1e9));
    config->push_back(CRP::Int("interval", "Samples to accumulate before rebuilding kd-tree", 10).range(1, 100000000));
    config->push_back(CRP::Int("incremental", "Search samples that haven't been indexed yet", 1).range(0, 1));
    config->push_back(CRP::Int("bucket_size", "Leaf size of the kd-tree", 10).range(1, 100000));
    config->push_back(CRP::Double("error_bound", "Relative distance error bound of the approximate search", 0.1).range(0, 1e9));
  }

  void configure(Configuration& config) override {
    SampleStoreProjector::configure(config);
    neighbors_ = config.get<size_t>("neighbors");
    locality_ = config.get<double>("locality");
    interval_ = config.get<size_t>("interval");
    incremental_ = config.get<bool>("incremental");
    bucket_ = config.get<size_t>("bucket_size");
    error_bound_ = config.get<double>("error_bound");
    points_.dims = inputs_;
    index_ = make_index(points_, bucket_, error_bound_);
    const size_t capacity = neighbors_ + std::min(interval_, capacity_);
    tree_index_.resize(capacity);
    tree_d2_.resize(capacity);
    best_index_.resize(neighbors_ + 1);
    best_d2_.resize(neighbors_ + 1);
    rebuild();
  }

  void finalize() override {
    if (!pending_.empty()) rebuild();
  }

  void project(const Vector& in, Projection* out) const override {
    if (static_cast<size_t>(in.size()) != inputs_) {
      throw ConfigError("input has " + std::to_string(in.size()) + " dimensions, expected " + std::to_string(inputs_),
                        path());
    }
    size_t n = 0;  // neighbours kept so far, sorted by distance
    auto offer = [&](size_t slot, double d2) {
      if (n == neighbors_ && d2 >= best_d2_[n - 1]) return;
      size_t j = n < neighbors_ ? n++ : n - 1;
      for (; j > 0 && best_d2_[j - 1] > d2; --j) best_d2_[j] = best_d2_[j - 1], best_index_[j] = best_index_[j - 1];
      best_d2_[j] = d2;
      best_index_[j] = slot;
    };
    // Overwritten slots may be among the tree's answers: ask for that many more.
    const size_t want = std::min(neighbors_ + overwritten_, points_.count);
    const size_t found = index_->search(in.data(), want, tree_index_.data(), tree_d2_.data());
    for (size_t j = 0; j < found; ++j)
      if (!dirty_[tree_index_[j]]) offer(tree_index_[j], tree_d2_[j]);
    if (incremental_) {
      for (size_t slot : pending_) offer(slot, (in_[slot] - in).squaredNorm());
    }
    out->set_weighted(n);
    if (out->query.size() != in.size()) out->query.resize(in.size());
    out->query = in;
    if (n == 0) return;
    const double h2 = locality_ * locality_ * best_d2_[n - 1];
    double total = 0;
    for (size_t j = 0; j < n; ++j) {
      const double w = h2 > 0 ? std::exp(-best_d2_[j] / h2) : 1.0;
      out->indices[j] = static_cast<int64_t>(best_index_[j]);
      out->weights[j] = w;
      total += w;
    }
    for (size_t j = 0; j < n; ++j) out->weights[j] /= total;
  }

 protected:
  std::string signature() const override {
    return SampleStoreProjector::signature() + " ann";
  }

  void stored(size_t slot) override {
    if (slot >= dirty_.size()) dirty_.resize(slot + 1, 0);
    if (!dirty_[slot]) {
      dirty_[slot] = 1;
      pending_.push_back(slot);
      if (slot < points_.count) ++overwritten_;
    }
    if (pending_.size() >= interval_) rebuild();
  }

  void rebuild() override {
    points_.count = count_;
    points_.data.resize(count_ * inputs_);
    for (size_t i = 0; i < count_; ++i)
      for (size_t d = 0; d < inputs_; ++d) points_.data[i * inputs_ + d] = in_[i][static_cast<Eigen::Index>(d)];
    index_->build();
    for (size_t slot : pending_) dirty_[slot] = 0;
    if (dirty_.size() < count_) dirty_.resize(count_, 0);
    pending_.clear();
    pending_.reserve(std::min(interval_, capacity_));
    overwritten_ = 0;
  }

 private:
  size_t neighbors_ = 20, interval_ = 10, bucket_ = 10, overwritten_ = 0;
  double locality_ = 1, error_bound_ = 0.1;
  bool incremental_ = true;
  Snapshot points_;
  std::unique_ptr<KdIndex> index_;
  std::vector<size_t> pending_;
  std::vector<char> dirty_;
  mutable std::vector<size_t> tree_index_, best_index_;
  mutable std::vector<double> tree_d2_, best_d2_;
};

GRL_REGISTER_TYPE(AnnSampleProjector, "projector/sample/ann",
                  "Projects onto samples found through approximate nearest-neighbor search",
                  "projector/neighbor", "projector/neighbor/ann");

}  // namespace
}  // namespace grl
