// mapping/policy/random and mapping/policy/discrete/random.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "grl/policies/policy.h"
#include "support/test_util.h"

namespace grl {
namespace {

TEST(RandomPolicy, ContinuousActionsAreUniformInTheRange) {
  auto tree = testing::build(
      "p: {type: mapping/policy/random, output_min: [-1, 0], output_max: [1, 10]}\n");
  auto* p = tree->get<Policy>("p");
  ASSERT_NE(p, nullptr);
  Observation obs;
  obs.v = Vector::Zero(2);
  const int n = 10000;
  Vector sum = Vector::Zero(2), lo = Vector::Constant(2, kInf), hi = Vector::Constant(2, -kInf);
  for (int k = 0; k < n; ++k) {
    Action a;
    p->act(k, obs, &a);
    ASSERT_EQ(a.v.size(), 2);
    EXPECT_EQ(a.type, ActionType::kExploratory);
    sum += a.v;
    lo = lo.cwiseMin(a.v);
    hi = hi.cwiseMax(a.v);
  }
  EXPECT_GE(lo[0], -1.0);
  EXPECT_LT(hi[0], 1.0);
  EXPECT_GE(lo[1], 0.0);
  EXPECT_LT(hi[1], 10.0);
  EXPECT_LT(lo[0], -0.99);
  EXPECT_GT(hi[1], 9.99);
  EXPECT_NEAR(sum[0] / n, 0.0, 5 * 2 / std::sqrt(12.0 * n));
  EXPECT_NEAR(sum[1] / n, 5.0, 5 * 10 / std::sqrt(12.0 * n));
}

TEST(RandomPolicy, TakesTheTaskActionRangeByDefault) {
  auto tree = testing::build("task: {type: task/pendulum/swingup}\np: {type: policy/random}\n");
  auto* p = tree->get<Policy>("p");
  Observation obs;
  obs.v = Vector::Zero(2);
  double lo = kInf, hi = -kInf;
  for (int k = 0; k < 2000; ++k) {
    Action a;
    p->act(k, obs, &a);
    lo = std::min(lo, a.v[0]);
    hi = std::max(hi, a.v[0]);
  }
  EXPECT_GE(lo, -3.0);
  EXPECT_LT(hi, 3.0);
  EXPECT_LT(lo, -2.9);
  EXPECT_GT(hi, 2.9);
}

TEST(RandomPolicy, BadRangesAreConfigurationErrors) {
  EXPECT_NE(
      testing::build_error("p: {type: mapping/policy/random, output_min: [1], output_max: [0]}\n")
          .find("below"),
      std::string::npos);
  EXPECT_NE(testing::build_error(
                "p: {type: mapping/policy/random, output_min: [0, 0], output_max: [1]}\n"),
            "");
}

TEST(DiscreteRandomPolicy, PicksEveryDiscreteActionEquallyOften) {
  auto tree = testing::build(
      "d: {type: discretizer/uniform, min: [-3, 0], max: [3, 1], steps: [3, 2]}\n"
      "p: {type: mapping/policy/discrete/random, discretizer: d}\n");
  auto* p = tree->get<Policy>("p");
  Observation obs;
  obs.v = Vector::Zero(1);
  const int n = 12000;
  std::map<std::pair<double, double>, int> counts;
  for (int k = 0; k < n; ++k) {
    Action a;
    p->act(k, obs, &a);
    ASSERT_EQ(a.v.size(), 2);
    counts[{a.v[0], a.v[1]}]++;
  }
  ASSERT_EQ(counts.size(), 6u);  // only the six discretizer points
  for (const auto& [point, count] : counts) {
    EXPECT_TRUE(point.first == -3 || point.first == 0 || point.first == 3);
    EXPECT_TRUE(point.second == 0 || point.second == 1);
    EXPECT_NEAR(count / double(n), 1 / 6.0, 5 * std::sqrt(1 / 6.0 * 5 / 6.0 / n));
  }
}

}  // namespace
}  // namespace grl
