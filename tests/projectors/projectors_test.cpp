// Feature values of the projectors for chosen inputs, computed by hand or by an independent
// implementation of the definition in the test, and their invariants.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "grl/projectors/projector.h"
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
  Projector* projector;
};

Built projector(const std::string& yaml) {
  Built b{testing::build(yaml), nullptr};
  b.projector = b.tree->get<Projector>("projector");
  EXPECT_NE(b.projector, nullptr);
  return b;
}

int64_t provided_memory(const ConfigTree& tree) {
  const Value* v = tree.value("projector/memory");
  EXPECT_NE(v, nullptr);
  return v ? std::get<int64_t>(*v) : -1;
}

// ---------------------------------------------------------------------------------------------
// projector/fourier

// Independent definition: feature k has coefficient digits c_d = (k / B^d) mod B (first dimension
// fastest), value cos or sin of pi c.s with s the input scaled to [0, 1].
double fourier_feature(const Vector& s, int order, size_t k, bool odd) {
  if (k == 0) return 1;
  double dot = 0;
  size_t rest = k;
  for (Eigen::Index d = 0; d < s.size(); ++d) {
    dot += static_cast<double>(rest % static_cast<size_t>(order + 1)) * s[d];
    rest /= static_cast<size_t>(order + 1);
  }
  return odd ? std::sin(M_PI * dot) : std::cos(M_PI * dot);
}

TEST(FourierProjector, FeaturesMatchTheIntendedBasisWhenOrderDiffersFromDimensions) {
  for (const std::string parity : {"even", "odd"}) {
    Built b = projector(
        "projector:\n  type: projector/fourier\n  input_min: [-1, 0, 2]\n  input_max: [1, 4, 3]\n"
        "  order: 2\n  parity: " + parity + "\n");
    // (order + 1)^D = 27 features; the reference defect would give (D + 1)^D = 64.
    EXPECT_EQ(b.projector->memory(), 27u);
    EXPECT_EQ(provided_memory(*b.tree), 27);
    const Vector in = vec({0.3, 1.0, 2.9});
    const Vector s = vec({0.65, 0.25, 0.9});
    Projection p;
    b.projector->project(in, &p);
    ASSERT_EQ(p.kind, Projection::Kind::kDense);
    ASSERT_EQ(p.dense.size(), 27);
    for (size_t k = 0; k < 27; ++k)
      EXPECT_NEAR(p.dense[static_cast<Eigen::Index>(k)], fourier_feature(s, 2, k, parity == "odd"), 1e-12)
          << parity << " feature " << k;
  }
}

TEST(FourierProjector, HandComputedFeaturesInOneDimension) {
  Built b = projector("projector:\n  type: projector/fourier\n  input_min: [0]\n  input_max: [2]\n  order: 3\n");
  Projection p;
  b.projector->project(vec({0.5}), &p);  // s = 0.25: cos(0), cos(pi/4), cos(pi/2), cos(3pi/4)
  ASSERT_EQ(p.dense.size(), 4);
  EXPECT_DOUBLE_EQ(p.dense[0], 1);
  EXPECT_NEAR(p.dense[1], std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(p.dense[2], 0, 1e-15);
  EXPECT_NEAR(p.dense[3], -std::sqrt(0.5), 1e-15);
}

TEST(FourierProjector, OddParityKeepsTheConstantFeature) {
  Built b = projector(
      "projector:\n  type: projector/fourier\n  input_min: [0, 0]\n  input_max: [1, 1]\n  order: 1\n  parity: odd\n");
  Projection p;
  b.projector->project(vec({0.5, 0.5}), &p);
  // Features c = (0,0), (1,0), (0,1), (1,1): 1 (forced), sin(pi/2), sin(pi/2), sin(pi).
  EXPECT_DOUBLE_EQ(p.dense[0], 1);
  EXPECT_NEAR(p.dense[1], 1, 1e-15);
  EXPECT_NEAR(p.dense[2], 1, 1e-15);
  EXPECT_NEAR(p.dense[3], 0, 1e-15);
}

TEST(FourierProjector, MultiVariantProjectionEqualsSingleProjections) {
  Built b = projector(
      "projector:\n  type: projector/fourier\n  input_min: [-3, -10, -2]\n  input_max: [3, 10, 2]\n  order: 3\n");
  const Vector in = vec({0.7, -4});
  std::vector<Vector> actions = {vec({-2}), vec({0}), vec({1.5})};
  std::vector<Projection> many;
  b.projector->project(in, actions, &many);
  ASSERT_GE(many.size(), 3u);
  for (size_t k = 0; k < actions.size(); ++k) {
    Projection one;
    b.projector->project(vec({0.7, -4, actions[k][0]}), &one);
    ASSERT_EQ(one.dense.size(), many[k].dense.size());
    EXPECT_LT((one.dense - many[k].dense).cwiseAbs().maxCoeff(), 1e-13);
  }
}

TEST(FourierProjector, RejectsMismatchedLimits) {
  EXPECT_NE(testing::build_error("projector:\n  type: projector/fourier\n  input_min: [0]\n  input_max: [1, 2]\n"), "");
  EXPECT_NE(testing::build_error("projector:\n  type: projector/fourier\n  input_min: [1]\n  input_max: [1]\n"), "");
}

// ---------------------------------------------------------------------------------------------
// projector/rbf (triangle) and projector/rbf/gauss

std::map<int64_t, double> as_map(const Projection& p) {
  std::map<int64_t, double> m;
  for (size_t j = 0; j < p.indices.size(); ++j) m[p.indices[j]] += p.weights[j];
  return m;
}

TEST(TriangleRbfProjector, HandComputedCornersAndWeights) {
  Built b = projector(
      "projector:\n  type: projector/rbf\n  input_min: [0, 0]\n  input_max: [1, 2]\n  steps: [3, 3]\n");
  EXPECT_EQ(b.projector->memory(), 9u);
  EXPECT_EQ(provided_memory(*b.tree), 9);
  Projection p;
  // Spacing (0.5, 1): (0.1, 0.5) is at grid (0.2, 0.5) in cell (0, 0).
  b.projector->project(vec({0.1, 0.5}), &p);
  ASSERT_EQ(p.indices.size(), 4u);
  std::map<int64_t, double> m = as_map(p);
  EXPECT_NEAR(m[0], 0.8 * 0.5, 1e-12);
  EXPECT_NEAR(m[1], 0.2 * 0.5, 1e-12);
  EXPECT_NEAR(m[3], 0.8 * 0.5, 1e-12);
  EXPECT_NEAR(m[4], 0.2 * 0.5, 1e-12);
  // (0.75, 1.25) is at grid (1.5, 1.25): cell (1, 1), indices 4, 5, 7, 8.
  b.projector->project(vec({0.75, 1.25}), &p);
  m = as_map(p);
  EXPECT_NEAR(m[4], 0.5 * 0.75, 1e-12);
  EXPECT_NEAR(m[5], 0.5 * 0.75, 1e-12);
  EXPECT_NEAR(m[7], 0.5 * 0.25, 1e-12);
  EXPECT_NEAR(m[8], 0.5 * 0.25, 1e-12);
}

TEST(TriangleRbfProjector, InputsAreClampedToTheGrid) {
  Built b = projector(
      "projector:\n  type: projector/rbf/triangle\n  input_min: [0, 0]\n  input_max: [1, 2]\n  steps: [3, 3]\n");
  Projection p;
  b.projector->project(vec({5, -1}), &p);  // clamps to grid point (2, 0): index 2
  std::map<int64_t, double> m = as_map(p);
  EXPECT_NEAR(m[2], 1, 1e-12);
  double total = 0;
  for (double w : p.weights) total += w;
  EXPECT_NEAR(total, 1, 1e-12);
}

TEST(TriangleRbfProjector, WeightsSumToOneAndInterpolateLinearFunctionsExactly) {
  Built b = projector(
      "projector:\n  type: projector/rbf\n  input_min: [-1, 0, 2]\n  input_max: [1, 3, 5]\n  steps: [4, 5, 3]\n");
  Rng rng(7);
  Projection p;
  for (int t = 0; t < 200; ++t) {
    const Vector x = vec({rng.uniform(-1, 1), rng.uniform(0, 3), rng.uniform(2, 5)});
    b.projector->project(x, &p);
    ASSERT_EQ(p.indices.size(), 8u);
    double total = 0, interpolated = 0;
    for (size_t j = 0; j < p.indices.size(); ++j) {
      total += p.weights[j];
      EXPECT_GE(p.weights[j], 0);
      // Reconstruct the center from its index (first dimension fastest) and interpolate
      // f(center) = c0 + 2 c1 - c2; multilinear interpolation reproduces linear functions.
      const int64_t i = p.indices[j];
      const double c0 = -1 + (i % 4) * (2.0 / 3), c1 = ((i / 4) % 5) * 0.75, c2 = 2 + (i / 20) * 1.5;
      interpolated += p.weights[j] * (c0 + 2 * c1 - c2);
    }
    EXPECT_NEAR(total, 1, 1e-12);
    EXPECT_NEAR(interpolated, x[0] + 2 * x[1] - x[2], 1e-12);
  }
}

TEST(GaussianRbfProjector, MatchesABruteForceOverAllCenters) {
  Built b = projector(
      "projector:\n  type: projector/rbf/gaussian\n  input_min: [0, -1]\n  input_max: [2, 1]\n  steps: [5, 9]\n"
      "  sigma: 1.5\n  cutoff: 0.01\n");
  EXPECT_EQ(b.projector->memory(), 45u);
  Projection p;
  for (const Vector& x : {vec({0.3, 0.2}), vec({1.99, -0.95}), vec({-0.5, 1.2})}) {
    b.projector->project(x, &p);
    std::map<int64_t, double> got = as_map(p), want;
    for (int i1 = 0; i1 < 9; ++i1) {
      for (int i0 = 0; i0 < 5; ++i0) {
        const double g0 = x[0] / 0.5 - i0, g1 = (x[1] + 1) / 0.25 - i1;
        const double d2 = g0 * g0 + g1 * g1;
        if (d2 < -1.5 * 1.5 * std::log(0.01)) want[i0 + 5 * i1] = std::exp(-d2 / (1.5 * 1.5));
      }
    }
    ASSERT_EQ(got.size(), want.size());
    for (const auto& [i, w] : want) EXPECT_NEAR(got[i], w, 1e-12) << i;
  }
}

// ---------------------------------------------------------------------------------------------
// projector/grid/index and projector/grid/position

const char* kGrid =
    "  discretizer:\n    type: discretizer/uniform\n    min: [0, 0]\n    max: [1, 1]\n    steps: [3, 2]\n";

TEST(GridIndexProjector, IndexIsFirstDimensionFastest) {
  Built b = projector(std::string("projector:\n  type: projector/grid/index\n") + kGrid);
  EXPECT_EQ(b.projector->memory(), 6u);
  Projection p;
  b.projector->project(vec({0.6, 0.9}), &p);  // nearest point (0.5, 1): index 1 + 3 * 1
  ASSERT_TRUE(p.binary());
  ASSERT_EQ(p.indices.size(), 1u);
  EXPECT_EQ(p.indices[0], 4);
  b.projector->project(vec({0.9, 0.1}), &p);  // (1, 0): index 2
  EXPECT_EQ(p.indices[0], 2);
}

TEST(GridPositionProjector, ProjectsOntoTheNearestGridPoint) {
  Built b = projector(std::string("projector:\n  type: projector/grid/position\n") + kGrid);
  Projection p;
  b.projector->project(vec({0.6, 0.4}), &p);
  ASSERT_EQ(p.kind, Projection::Kind::kDense);
  EXPECT_EQ(p.dense, vec({0.5, 0}));
}

// ---------------------------------------------------------------------------------------------
// projector/identity, projector/monomial

TEST(IdentityProjector, ReturnsTheInput) {
  Built b = projector("projector:\n  type: projector/identity\n");
  Projection p;
  b.projector->project(vec({1, -2, 3}), &p);
  EXPECT_EQ(p.kind, Projection::Kind::kDense);
  EXPECT_EQ(p.dense, vec({1, -2, 3}));
}

TEST(MonomialProjector, HandComputedMonomialsAroundTheOrigin) {
  Built b = projector("projector:\n  type: projector/monomial\n  operating_input: [1, 0]\n  degree: 2\n");
  EXPECT_EQ(b.projector->memory(), 6u);  // C(2 + 2, 2)
  Projection p;
  b.projector->project(vec({3, 2}), &p);  // (x - o) = (2, 2): 1, x0, x1, x0^2, x0 x1, x1^2
  EXPECT_EQ(p.dense, vec({1, 2, 2, 4, 4, 4}));
  b.projector->project(vec({0, 3}), &p);  // (-1, 3)
  EXPECT_EQ(p.dense, vec({1, -1, 3, 1, -3, 9}));
}

TEST(MonomialProjector, FeatureCountIsBinomial) {
  Built b = projector("projector:\n  type: projector/monomial\n  operating_input: [0, 0, 0]\n  degree: 3\n");
  EXPECT_EQ(b.projector->memory(), 20u);  // C(6, 3)
}

// ---------------------------------------------------------------------------------------------
// projector/pre/*

TEST(NormalizingPreProjector, MapsTheBoxOntoTheUnitCube) {
  Built b = projector(
      "projector:\n  type: projector/pre/normalizing\n  input_min: [-2, 10]\n  input_max: [2, 20]\n"
      "  projector:\n    type: projector/identity\n");
  Projection p;
  b.projector->project(vec({-2, 20}), &p);
  EXPECT_EQ(p.dense, vec({0, 1}));
  b.projector->project(vec({1, 12.5}), &p);
  EXPECT_NEAR(p.dense[0], 0.75, 1e-15);
  EXPECT_NEAR(p.dense[1], 0.25, 1e-15);
  Rng rng(9);
  for (int t = 0; t < 100; ++t) {
    b.projector->project(vec({rng.uniform(-2, 2), rng.uniform(10, 20)}), &p);
    EXPECT_GE(p.dense.minCoeff(), 0);
    EXPECT_LE(p.dense.maxCoeff(), 1);
  }
}

TEST(PeakedPreProjector, WarpsAroundTheCenter) {
  Built b = projector(
      "projector:\n  type: projector/pre/peaked\n  peaking: [1, 0]\n  input_min: [0, 0]\n  input_max: [4, 4]\n"
      "  projector:\n    type: projector/identity\n");
  Projection p;
  // s = 0.75 -> u = 0.5 -> 0.5 * 2 / 1.5 = 2/3 -> (2/3 + 1) / 2 = 5/6; p = 0 leaves s alone.
  b.projector->project(vec({3, 3}), &p);
  EXPECT_NEAR(p.dense[0], 5.0 / 6, 1e-15);
  EXPECT_NEAR(p.dense[1], 0.75, 1e-15);
  for (double x : {0.0, 2.0, 4.0}) {  // edges and center stay
    b.projector->project(vec({x, x}), &p);
    EXPECT_NEAR(p.dense[0], x / 4, 1e-15);
  }
}

TEST(ScalingPreProjector, ScalesElementwise) {
  Built b = projector(
      "projector:\n  type: projector/pre/scaling\n  scaling: [2, -1]\n  projector:\n    type: projector/identity\n");
  Projection p;
  b.projector->project(vec({3, 4}), &p);
  EXPECT_EQ(p.dense, vec({6, -4}));
}

TEST(NormalizingPreProjector, MultiVariantProjectionEqualsSingleProjections) {
  Built b = projector(
      "projector:\n  type: projector/pre/normalizing\n  input_min: [0, -1]\n  input_max: [2, 1]\n"
      "  projector:\n    type: projector/fourier\n    input_min: [0, 0]\n    input_max: [1, 1]\n    order: 2\n");
  std::vector<Vector> actions = {vec({-1}), vec({0.5})};
  std::vector<Projection> many;
  b.projector->project(vec({1.2}), actions, &many);
  for (size_t k = 0; k < actions.size(); ++k) {
    Projection one;
    b.projector->project(vec({1.2, actions[k][0]}), &one);
    EXPECT_LT((one.dense - many[k].dense).cwiseAbs().maxCoeff(), 1e-13);
  }
}

// ---------------------------------------------------------------------------------------------
// projector/multi, projector/split

TEST(MultiProjector, UnionOffsetsTheSecondProjection) {
  Built m = projector(
      "projector:\n  type: projector/multi\n"
      "  projector1:\n    type: projector/grid/index\n    discretizer:\n      type: discretizer/uniform\n"
      "      min: [0, 0]\n      max: [1, 1]\n      steps: [3, 2]\n"
      "  projector2:\n    type: projector/grid/index\n    discretizer:\n      type: discretizer/uniform\n"
      "      min: [0, 0]\n      max: [1, 1]\n      steps: [2, 2]\n");
  EXPECT_EQ(m.projector->memory(), 10u);
  Projection p;
  m.projector->project(vec({0.6, 0.9}), &p);
  ASSERT_TRUE(p.binary());
  ASSERT_EQ(p.indices.size(), 2u);
  EXPECT_EQ(p.indices[0], 4);
  EXPECT_EQ(p.indices[1], 6 + 3);  // (1, 1) of the 2x2 grid, after 6 features
}

TEST(MultiProjector, IndicatorSelectsOneProjector) {
  Built m = projector(
      "projector:\n  type: projector/multi\n  dim: 1\n  memories: [5, 5]\n"
      "  projector1:\n    type: projector/identity\n  projector2:\n    type: projector/identity\n");
  Projection p;
  m.projector->project(vec({3, 0}), &p);
  EXPECT_EQ(p.kind, Projection::Kind::kDense);
  EXPECT_EQ(p.dense, vec({3, 0}));
  m.projector->project(vec({3, 1}), &p);  // second: dense entries become indices 5, 6
  ASSERT_EQ(p.kind, Projection::Kind::kIndex);
  EXPECT_EQ(p.indices, (std::vector<int64_t>{5, 6}));
  EXPECT_EQ(p.weights, (std::vector<double>{3, 1}));
}

TEST(SplitProjector, EachSetHasItsOwnFeatures) {
  Built b = projector(
      "projector:\n  type: projector/split\n  index: [1, 0]\n"
      "  discretizer:\n    type: discretizer/uniform\n    min: [0]\n    max: [1]\n    steps: [2]\n"
      "  projector:\n    type: projector/rbf\n    input_min: [0]\n    input_max: [1]\n    steps: [3]\n");
  EXPECT_EQ(b.projector->memory(), 6u);
  EXPECT_EQ(provided_memory(*b.tree), 6);
  Projection p;
  b.projector->project(vec({0.9, 0.25}), &p);  // set 1; rbf over 0.25: indices 0, 1 (0.5 each)
  std::map<int64_t, double> m = as_map(p);
  EXPECT_NEAR(m[3], 0.5, 1e-12);
  EXPECT_NEAR(m[4], 0.5, 1e-12);
  b.projector->project(vec({0.1, 0.25}), &p);  // set 0
  m = as_map(p);
  EXPECT_NEAR(m[0], 0.5, 1e-12);
  EXPECT_NEAR(m[1], 0.5, 1e-12);
}

}  // namespace
}  // namespace grl
