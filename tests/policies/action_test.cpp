// mapping/policy/action, mapping/policy/parameterized/action and mapping/policy/post/noise:
// the representation's output, Gaussian and Ornstein-Uhlenbeck noise statistics, clipping,
// episode resets and decay.
#include <gtest/gtest.h>

#include <cmath>

#include "grl/policies/policy.h"
#include "policies/fakes.h"
#include "support/test_util.h"

namespace grl {
namespace {

using testing::vec;

// A post/noise policy around a zero-gain PID (which outputs 0, or the clip of 0).
std::string noise_yaml(const std::string& extra) {
  return R"(
policy:
  type: mapping/policy/post/noise
  policy:
    type: mapping/policy/parameterized/pid
    setpoint: [0, 0]
    outputs: 2
)" + extra;
}

TEST(NoisePolicy, GaussianNoiseHasTheRequestedSpreadPerDimension) {
  auto tree = testing::build(noise_yaml("  sigma: [0.5, 2]\n"), 11);
  auto* p = tree->get<Policy>("policy");
  Observation obs;
  obs.v = vec({0, 0});
  Action a;
  const int n = 20000;
  Vector sum = Vector::Zero(2), sq = Vector::Zero(2);
  double lag = 0, prev = 0;
  for (int k = 0; k < n; ++k) {
    p->act(k, obs, &a);
    sum += a.v;
    sq += a.v.cwiseProduct(a.v);
    lag += a.v[0] * prev;
    prev = a.v[0];
  }
  EXPECT_EQ(a.type, ActionType::kExploratory);
  EXPECT_NEAR(sum[0] / n, 0, 0.02);  // se = 0.5 / sqrt(20000) = 0.0035
  EXPECT_NEAR(sum[1] / n, 0, 0.08);
  EXPECT_NEAR(std::sqrt(sq[0] / n), 0.5, 0.02);
  EXPECT_NEAR(std::sqrt(sq[1] / n), 2.0, 0.08);
  EXPECT_NEAR(lag / n / (0.25), 0, 0.05);  // theta = 1: no autocorrelation
}

TEST(NoisePolicy, OrnsteinUhlenbeckNoiseIsAutocorrelated) {
  // n <- (1 - theta) n + N(0, sigma): stationary variance sigma^2 / (1 - (1-theta)^2), lag-1
  // autocorrelation 1 - theta.
  auto tree = testing::build(noise_yaml("  sigma: [0.3]\n  theta: [0.2]\n"), 12);
  auto* p = tree->get<Policy>("policy");
  Observation obs;
  obs.v = vec({0, 0});
  Action a;
  const int n = 50000;
  double sq = 0, lag = 0, prev = 0;
  for (int k = 0; k < n; ++k) {
    p->act(k + 1, obs, &a);  // never an episode start: one long process
    if (k >= 100) {
      sq += a.v[0] * a.v[0];
      lag += a.v[0] * prev;
    }
    prev = a.v[0];
  }
  const double var = sq / (n - 100);
  EXPECT_NEAR(var, 0.09 / (1 - 0.64), 0.02);
  EXPECT_NEAR(lag / (n - 100) / var, 0.8, 0.02);
}

TEST(NoisePolicy, NoiseRestartsAtEpisodeStartAndIsClipped) {
  auto tree = testing::build(noise_yaml("  sigma: [1]\n  theta: [0.01]\n  output_min: [-0.5, -0.5]\n  output_max: [0.5, 0.5]\n"), 13);
  auto* p = tree->get<Policy>("policy");
  Observation obs;
  obs.v = vec({0, 0});
  Action a;
  // After a long near-random-walk the noise is large; an episode start brings it back to one
  // N(0, 1) draw.
  double first_abs = 0;
  int starts = 2000;
  for (int e = 0; e < starts; ++e) {
    p->act(0, obs, &a);
    EXPECT_LE(a.v.cwiseAbs().maxCoeff(), 0.5);
    first_abs += std::abs(a.v[0]) < 0.5;
    for (int k = 1; k < 5; ++k) p->act(k, obs, &a);
  }
  // P(|N(0,1)| < 0.5) = 0.383: the first action of an episode is an unclipped draw that often.
  EXPECT_NEAR(first_abs / starts, 0.383, 0.04);
}

TEST(NoisePolicy, DecayShrinksSigmaPerEpisode) {
  auto tree = testing::build(noise_yaml("  sigma: [1]\n  decay_rate: 0.5\n"), 14);
  auto* p = tree->get<Policy>("policy");
  Observation obs;
  obs.v = vec({0, 0});
  Action a;
  // Episode e has sigma 0.5^(e+1) (decay applies at every start, the first included).
  for (int e = 0; e < 4; ++e) {
    double sq = 0;
    p->act(0, obs, &a);
    sq += a.v[0] * a.v[0];
    for (int k = 1; k < 4000; ++k) {
      p->act(k, obs, &a);
      sq += a.v[0] * a.v[0];
    }
    EXPECT_NEAR(std::sqrt(sq / 4000), std::pow(0.5, e + 1), 0.05 * std::pow(0.5, e + 1)) << e;
  }
}

TEST(NoisePolicy, WithoutSigmaTheInnerActionPassesUnchanged) {
  auto tree = testing::build(R"(
policy:
  type: mapping/policy/post/noise
  policy:
    type: mapping/policy/parameterized/state_feedback
    operating_state: [0]
    operating_action: [0.25]
    gains: [1]
)");
  Observation obs;
  obs.v = vec({-1});
  Action a;
  tree->get<Policy>("policy")->act(0, obs, &a);
  EXPECT_DOUBLE_EQ(a.v[0], 1.25);
  EXPECT_EQ(a.type, ActionType::kGreedy);
}

TEST(ActionPolicy, OutputsTheRepresentationClippedAndExposesItsParameters) {
  auto tree = testing::build(R"(
policy:
  type: mapping/policy/parameterized/action
  output_min: [-1]
  output_max: [0.5]
  projector:
    type: projector/tile_coding
    tilings: 4
    memory: 256
    resolution: [1]
  representation:
    type: representation/parameterized/linear
    init_min: [0.3]
    init_max: [0.3]
    memory: 256
)");
  auto* p = tree->get<ParameterizedPolicy>("policy");
  ASSERT_NE(p, nullptr);
  Observation obs;
  obs.v = vec({0.2});
  Action a;
  p->act(0, obs, &a);
  EXPECT_DOUBLE_EQ(a.v[0], 0.3);
  EXPECT_EQ(a.type, ActionType::kGreedy);
  EXPECT_EQ(p->size(), 256u);
  p->set_params(Vector::Constant(256, 2.0));
  p->act(1, obs, &a);
  EXPECT_DOUBLE_EQ(a.v[0], 0.5);  // 2 clipped to output_max
  p->set_params(Vector::Constant(256, -0.75));
  p->act(1, obs, &a);
  EXPECT_DOUBLE_EQ(a.v[0], -0.75);
}

}  // namespace
}  // namespace grl
