// projector/sample/ann and projector/sample/ertree: neighbours against a brute-force search, the
// weighting function, the store ring, and the extra-trees invariants.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "grl/projectors/sample.h"
#include "support/test_util.h"

namespace grl {
namespace {

Vector vec(std::initializer_list<double> v) {
  Vector r(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) r[i++] = x;
  return r;
}

struct Built {
  std::unique_ptr<ConfigTree> tree;
  SampleProjector* projector;
};

Built sample_projector(const std::string& yaml) {
  Built b{testing::build(yaml), nullptr};
  b.projector = b.tree->get<SampleProjector>("projector");
  EXPECT_NE(b.projector, nullptr);
  return b;
}

// The k nearest stored samples by brute force: (squared distance, index), sorted.
std::vector<std::pair<double, int64_t>> brute_force(const SampleProjector& s, const Vector& q, size_t k) {
  std::vector<std::pair<double, int64_t>> all;
  for (size_t i = 0; i < s.samples(); ++i) all.emplace_back((s.sample_input(i) - q).squaredNorm(), static_cast<int64_t>(i));
  std::sort(all.begin(), all.end());
  all.resize(std::min(k, all.size()));
  return all;
}

TEST(AnnSampleProjector, ExactSearchFindsTheBruteForceNeighboursWithGaussianWeights) {
  Built b = sample_projector(
      "projector:\n  type: projector/sample/ann\n  samples: 1000\n  neighbors: 7\n  locality: 0.5\n"
      "  interval: 50\n  error_bound: 0\n  inputs: 3\n");
  Rng rng(3);
  for (int i = 0; i < 420; ++i)  // 400 indexed, 20 pending (searched linearly)
    b.projector->push(vec({rng.uniform(), rng.uniform(), rng.uniform()}), vec({static_cast<double>(i)}));
  EXPECT_EQ(b.projector->samples(), 420u);
  Projection p;
  for (int t = 0; t < 50; ++t) {
    const Vector q = vec({rng.uniform(), rng.uniform(), rng.uniform()});
    b.projector->project(q, &p);
    const auto want = brute_force(*b.projector, q, 7);
    ASSERT_EQ(p.indices.size(), 7u);
    EXPECT_EQ(p.query, q);
    const double h2 = 0.25 * want.back().first;
    double total = 0;
    for (const auto& w : want) total += std::exp(-w.first / h2);
    for (size_t j = 0; j < 7; ++j) {
      EXPECT_EQ(p.indices[j], want[j].second);
      EXPECT_NEAR(p.weights[j], std::exp(-want[j].first / h2) / total, 1e-12);
    }
  }
}

TEST(AnnSampleProjector, ApproximateSearchStaysWithinTheErrorBound) {
  Built b = sample_projector(
      "projector:\n  type: projector/sample/ann\n  neighbors: 5\n  error_bound: 0.5\n  inputs: 2\n  interval: 100\n");
  Rng rng(4);
  for (int i = 0; i < 800; ++i) b.projector->push(vec({rng.uniform(), rng.uniform()}), vec({0}));
  b.projector->finalize();
  Projection p;
  for (int t = 0; t < 50; ++t) {
    const Vector q = vec({rng.uniform(), rng.uniform()});
    b.projector->project(q, &p);
    const auto want = brute_force(*b.projector, q, 5);
    ASSERT_EQ(p.indices.size(), 5u);
    // Every returned neighbour is within (1 + eps) of the true k-th distance.
    for (int64_t i : p.indices)
      EXPECT_LE(std::sqrt((b.projector->sample_input(static_cast<size_t>(i)) - q).squaredNorm()),
                1.5 * std::sqrt(want.back().first) + 1e-12);
  }
}

TEST(AnnSampleProjector, StoreIsARingAndOverwrittenSamplesAreNotFoundAtTheirOldPlace) {
  Built b = sample_projector(
      "projector:\n  type: projector/sample/ann\n  samples: 4\n  neighbors: 1\n  interval: 100\n  inputs: 1\n");
  for (int i = 0; i < 4; ++i) b.projector->push(vec({static_cast<double>(i)}), vec({static_cast<double>(i)}));
  b.projector->finalize();
  b.projector->push(vec({10}), vec({10}));  // replaces sample 0 (input 0)
  EXPECT_EQ(b.projector->samples(), 4u);
  Projection p;
  b.projector->project(vec({0}), &p);
  ASSERT_EQ(p.indices.size(), 1u);
  EXPECT_EQ(b.projector->sample_input(static_cast<size_t>(p.indices[0]))[0], 1);
  b.projector->project(vec({9}), &p);  // found before the next rebuild (incremental)
  EXPECT_EQ(b.projector->sample_input(static_cast<size_t>(p.indices[0]))[0], 10);
}

TEST(AnnSampleProjector, NonIncrementalSearchOnlySeesIndexedSamples) {
  Built b = sample_projector(
      "projector:\n  type: projector/sample/ann\n  neighbors: 1\n  interval: 100\n  incremental: 0\n  inputs: 1\n");
  b.projector->push(vec({0}), vec({0}));
  b.projector->finalize();
  b.projector->push(vec({5}), vec({5}));
  Projection p;
  b.projector->project(vec({5}), &p);
  ASSERT_EQ(p.indices.size(), 1u);
  EXPECT_EQ(p.indices[0], 0);
  b.projector->finalize();
  b.projector->project(vec({5}), &p);
  EXPECT_EQ(p.indices[0], 1);
}

TEST(AnnSampleProjector, ResetEmptiesTheStore) {
  Built b = sample_projector("projector:\n  type: projector/sample/ann\n  inputs: 1\n");
  b.projector->push(vec({0}), vec({0}));
  b.projector->reset();
  EXPECT_EQ(b.projector->samples(), 0u);
  Projection p;
  b.projector->project(vec({0}), &p);
  EXPECT_TRUE(p.indices.empty());
}

const char* kForest =
    "projector:\n  type: projector/sample/ertree\n  samples: 5000\n  trees: 10\n  splits: 2\n  leaf_size: 1\n"
    "  inputs: 2\n  outputs: 1\n";

TEST(ErTreeSampleProjector, EmptyBeforeTheFirstBuildAndWeightsSumToOne) {
  Built b = sample_projector(kForest);
  Rng rng(5);
  for (int i = 0; i < 300; ++i) {
    const Vector x = vec({rng.uniform(), rng.uniform()});
    b.projector->push(x, vec({x[0] + x[1]}));
  }
  Projection p;
  b.projector->project(vec({0.5, 0.5}), &p);
  EXPECT_TRUE(p.indices.empty());
  b.projector->finalize();
  for (int t = 0; t < 20; ++t) {
    b.projector->project(vec({rng.uniform(), rng.uniform()}), &p);
    ASSERT_GE(p.indices.size(), 10u);  // at least one sample per tree
    double total = 0;
    for (double w : p.weights) total += w;
    EXPECT_NEAR(total, 1, 1e-12);
  }
}

TEST(ErTreeSampleProjector, FullyGrownTreesIsolateEveryTrainingSample) {
  // With leaf_size 1 and distinct inputs each leaf holds one sample, so a training input falls in
  // its own leaf in every tree.
  Built b = sample_projector(kForest);
  Rng rng(6);
  std::vector<Vector> xs;
  for (int i = 0; i < 200; ++i) {
    xs.push_back(vec({rng.uniform(), rng.uniform()}));
    b.projector->push(xs.back(), vec({static_cast<double>(i)}));
  }
  b.projector->finalize();
  Projection p;
  for (int i = 0; i < 200; i += 17) {
    b.projector->project(xs[static_cast<size_t>(i)], &p);
    ASSERT_EQ(p.indices.size(), 10u);
    for (int64_t j : p.indices) EXPECT_EQ(j, i);
  }
}

TEST(ErTreeSampleProjector, LeavesRespectLeafSizeAndSplitsSeparateOutputs) {
  Built b = sample_projector(
      "projector:\n  type: projector/sample/ertree\n  trees: 5\n  splits: 2\n  leaf_size: 8\n  inputs: 2\n  outputs: 1\n");
  // The output depends only on input 0 (a step at 0.5): pure leaves never straddle the step.
  Rng rng(8);
  for (int i = 0; i < 400; ++i) {
    const Vector x = vec({rng.uniform(), rng.uniform()});
    b.projector->push(x, vec({x[0] < 0.5 ? 0.0 : 1.0}));
  }
  b.projector->finalize();
  Projection p;
  for (int t = 0; t < 30; ++t) {
    b.projector->project(vec({rng.uniform(), rng.uniform()}), &p);
    // Entries come leaf by leaf, each leaf's samples with weight 1 / (5 |leaf|). A leaf holds at
    // most 8 samples unless all its outputs are equal (then it is never split).
    size_t j = 0, leaves = 0;
    while (j < p.indices.size()) {
      const size_t leaf = static_cast<size_t>(std::lround(1.0 / (5 * p.weights[j])));
      ASSERT_GE(leaf, 1u);
      ASSERT_LE(j + leaf, p.indices.size());
      if (leaf > 8) {
        const double first = b.projector->sample_output(static_cast<size_t>(p.indices[j]))[0];
        for (size_t l = j; l < j + leaf; ++l)
          EXPECT_EQ(b.projector->sample_output(static_cast<size_t>(p.indices[l]))[0], first);
      }
      j += leaf;
      ++leaves;
    }
    EXPECT_EQ(leaves, 5u);
  }
  // Determinism: the same seed builds the same forest.
  Built c = sample_projector(
      "projector:\n  type: projector/sample/ertree\n  trees: 5\n  splits: 2\n  leaf_size: 8\n  inputs: 2\n  outputs: 1\n");
  Rng again(8);
  for (int i = 0; i < 400; ++i) {
    const Vector x = vec({again.uniform(), again.uniform()});
    c.projector->push(x, vec({x[0] < 0.5 ? 0.0 : 1.0}));
  }
  c.projector->finalize();
  Projection q1, q2;
  b.projector->project(vec({0.3, 0.7}), &q1);
  c.projector->project(vec({0.3, 0.7}), &q2);
  EXPECT_EQ(q1, q2);
}

}  // namespace
}  // namespace grl
