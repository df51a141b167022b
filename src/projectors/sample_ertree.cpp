// projector/sample/ertree: projects an input onto the stored samples that share its leaves in a
// forest of extremely randomized trees (Geurts, Ernst and Wehenkel, "Extremely randomized trees",
// Machine Learning 63(1), 2006), built over the store on finalize().
//
// Each of the `trees` trees splits a node of samples S unless |S| <= leaf_size (so leaves hold at
// most leaf_size samples; Geurts' n_min is leaf_size + 1), all inputs are constant in S, or all
// outputs are constant in S. Otherwise it draws `splits` (K) input
// dimensions among those not constant in S (all of them if fewer), a cut uniformly between the
// minimum and maximum of each in S, and keeps the cut with the largest variance reduction of the
// outputs (summed over output dimensions); inputs below the cut go left.
//
// The projection lists, for every tree, the samples of the leaf the input falls in with weight
// 1 / (trees * leaf size), so the weights sum to 1 and an order-0 representation/llr over it is
// the forest's prediction. Before the first finalize() the projection is empty. Randomness comes
// from the projector's own stream.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "sample_store.h"

namespace grl {
namespace {

class ErTreeSampleProjector : public SampleStoreProjector {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    SampleStoreProjector::request(role, config);
    config->push_back(CRP::Int("trees", "Number of trees in the forest", 20).range(1, 100000));
    config->push_back(CRP::Int("splits", "Number of candidate splits", 5).range(1, 100000));
    config->push_back(CRP::Int("leaf_size", "Maximum number of samples in a leaf", 5).range(1, 100000000));
    config->push_back(CRP::Int("outputs", "Number of output dimensions", 1).range(1, 100000));
  }

  void configure(Configuration& config) override {
    trees_ = config.get<size_t>("trees");
    splits_ = config.get<size_t>("splits");
    leaf_size_ = config.get<size_t>("leaf_size");
    fixed_outputs_ = config.get<size_t>("outputs");
    SampleStoreProjector::configure(config);
    forest_.assign(trees_, Tree());
  }

  void finalize() override { rebuild(); }

  void project(const Vector& in, Projection* out) const override {
    if (static_cast<size_t>(in.size()) != inputs_) {
      throw ConfigError("input has " + std::to_string(in.size()) + " dimensions, expected " + std::to_string(inputs_),
                        path());
    }
    out->set_weighted(0);
    if (out->query.size() != in.size()) out->query.resize(in.size());
    out->query = in;
    if (!built_) return;
    const double share = 1.0 / static_cast<double>(trees_);
    for (const Tree& tree : forest_) {
      int32_t n = 0;
      while (tree.nodes[static_cast<size_t>(n)].dim >= 0) {
        const Node& node = tree.nodes[static_cast<size_t>(n)];
        n = in[node.dim] < node.cut ? node.left : node.right;
      }
      const Node& leaf = tree.nodes[static_cast<size_t>(n)];
      const double w = share / static_cast<double>(leaf.count);
      for (uint32_t j = 0; j < leaf.count; ++j) {
        out->indices.push_back(static_cast<int64_t>(tree.samples[leaf.first + j]));  // capacity is kept
        out->weights.push_back(w);
      }
    }
  }

 protected:
  std::string signature() const override {
    return SampleStoreProjector::signature() + " ertree " + std::to_string(fixed_outputs_);
  }

  void stored(size_t) override {}

  void rebuild() override {
    built_ = count_ > 0;
    if (!built_) return;
    for (Tree& tree : forest_) {
      tree.nodes.clear();
      tree.samples.resize(count_);
      std::iota(tree.samples.begin(), tree.samples.end(), 0u);
      grow(&tree, 0, static_cast<uint32_t>(count_));
    }
  }

 private:
  struct Node {
    int32_t dim = -1;  // -1: leaf
    double cut = 0;
    int32_t left = -1, right = -1;
    uint32_t first = 0, count = 0;  // leaf: samples[first, first + count)
  };
  struct Tree {
    std::vector<Node> nodes;
    std::vector<uint32_t> samples;
  };

  // Builds the subtree of samples[first, first + count) and returns its node index.
  int32_t grow(Tree* tree, uint32_t first, uint32_t count) {
    const int32_t id = static_cast<int32_t>(tree->nodes.size());
    tree->nodes.push_back(Node());
    tree->nodes.back().first = first;
    tree->nodes.back().count = count;
    uint32_t* s = tree->samples.data() + first;
    if (count <= leaf_size_ || constant_outputs(s, count)) return id;

    // Input ranges in S; candidate dimensions are those not constant.
    lo_.assign(inputs_, kInf);
    hi_.assign(inputs_, -kInf);
    for (uint32_t j = 0; j < count; ++j) {
      const Vector& x = in_[s[j]];
      for (size_t d = 0; d < inputs_; ++d) {
        lo_[d] = std::min(lo_[d], x[static_cast<Eigen::Index>(d)]);
        hi_[d] = std::max(hi_[d], x[static_cast<Eigen::Index>(d)]);
      }
    }
    candidates_.clear();
    for (size_t d = 0; d < inputs_; ++d)
      if (hi_[d] > lo_[d]) candidates_.push_back(d);
    if (candidates_.empty()) return id;

    // K dimensions without replacement (partial Fisher-Yates), a random cut in each.
    const size_t k = std::min(splits_, candidates_.size());
    double best_score = -kInf, best_cut = 0;
    size_t best_dim = 0;
    for (size_t c = 0; c < k; ++c) {
      const size_t pick = c + static_cast<size_t>(rng().integer(candidates_.size() - c));
      std::swap(candidates_[c], candidates_[pick]);
      const size_t d = candidates_[c];
      double cut = rng().uniform(lo_[d], hi_[d]);
      if (!(cut > lo_[d])) cut = hi_[d];  // keeps both sides non-empty
      const double score = reduction(s, count, d, cut);
      if (score > best_score) best_score = score, best_dim = d, best_cut = cut;
    }

    // Partition: inputs below the cut first.
    uint32_t* mid = std::partition(s, s + count, [&](uint32_t i) {
      return in_[i][static_cast<Eigen::Index>(best_dim)] < best_cut;
    });
    const uint32_t left_count = static_cast<uint32_t>(mid - s);
    const int32_t left = grow(tree, first, left_count);
    const int32_t right = grow(tree, first + left_count, count - left_count);
    Node& node = tree->nodes[static_cast<size_t>(id)];
    node.dim = static_cast<int32_t>(best_dim);
    node.cut = best_cut;
    node.left = left;
    node.right = right;
    return id;
  }

  bool constant_outputs(const uint32_t* s, uint32_t count) const {
    for (uint32_t j = 1; j < count; ++j)
      if (out_[s[j]] != out_[s[0]]) return false;
    return true;
  }

  // |S| var(S) - |L| var(L) - |R| var(R), summed over outputs (the variance reduction times |S|).
  double reduction(const uint32_t* s, uint32_t count, size_t dim, double cut) {
    sum_l_.setZero(static_cast<Eigen::Index>(outputs_));
    sum_r_.setZero(static_cast<Eigen::Index>(outputs_));
    uint32_t nl = 0;
    for (uint32_t j = 0; j < count; ++j) {
      const Vector& y = out_[s[j]];
      if (in_[s[j]][static_cast<Eigen::Index>(dim)] < cut) {
        sum_l_ += y;
        ++nl;
      } else {
        sum_r_ += y;
      }
    }
    const uint32_t nr = count - nl;
    // n var = sum y^2 - (sum y)^2 / n for each side; the sum of squares cancels.
    const double total = (sum_l_ + sum_r_).squaredNorm() / count;
    const double left = nl ? sum_l_.squaredNorm() / nl : 0;
    const double right = nr ? sum_r_.squaredNorm() / nr : 0;
    return left + right - total;
  }

  size_t trees_ = 20, splits_ = 5, leaf_size_ = 5;
  bool built_ = false;
  std::vector<Tree> forest_;
  std::vector<double> lo_, hi_;
  std::vector<size_t> candidates_;
  Vector sum_l_, sum_r_;
};

GRL_REGISTER_TYPE(ErTreeSampleProjector, "projector/sample/ertree",
                  "Projects onto samples found through the Extra-trees algorithm by Geurts et al.");

}  // namespace
}  // namespace grl
