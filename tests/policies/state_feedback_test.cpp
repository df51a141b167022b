// mapping/policy/parameterized/state_feedback: u = u0 + L (x0 - x), gain layout, clipping,
// the all-zero-gains random fallback and the solver interface.
#include <gtest/gtest.h>

#include "grl/policies/policy.h"
#include "policies/fakes.h"
#include "support/test_util.h"

namespace grl {
namespace {

using testing::vec;

Vector act(Policy* p, const Vector& x, ActionType* type = nullptr) {
  Observation obs;
  obs.v = x;
  Action a;
  p->act(1, obs, &a);
  if (type) *type = a.type;
  return a.v;
}

const char* kYaml = R"(
policy:
  type: mapping/policy/parameterized/state_feedback
  operating_state: [1, 2]
  operating_action: [0.5, -0.5]
  gains: [1, 2, 3, 4]
  output_min: [-10, -10]
  output_max: [8, 9]
)";

TEST(StateFeedbackPolicy, HandComputedActionWithInputMajorGains) {
  auto tree = testing::build(kYaml);
  auto* p = tree->get<Policy>("policy");
  // x0 - x = [1, 2]; L = [[1, 3], [2, 4]] (gains are in1_out1, in1_out2, in2_out1, in2_out2).
  const Vector u = act(p, vec({0, 0}));
  EXPECT_DOUBLE_EQ(u[0], 0.5 + 1 * 1 + 3 * 2);
  EXPECT_DOUBLE_EQ(u[1], 9);  // -0.5 + 2*1 + 4*2 = 9.5, clipped to 9
  const Vector at_operating_point = act(p, vec({1, 2}));
  EXPECT_EQ(at_operating_point, vec({0.5, -0.5}));
  const Vector low = act(p, vec({10, 10}));  // x0 - x = [-9, -8]
  EXPECT_DOUBLE_EQ(low[0], -10);               // 0.5 - 9 - 24 clipped
  EXPECT_DOUBLE_EQ(low[1], -10);
}

TEST(StateFeedbackPolicy, SetOperatingPointFromASolver) {
  auto tree = testing::build(kYaml);
  auto* p = tree->get<StateFeedbackPolicy>("policy");
  ASSERT_NE(p, nullptr);
  Matrix L(2, 2);
  L << 0.5, 0, 0, -1;
  p->set_operating_point(vec({0, 0}), vec({1, 1}), L);
  const Vector u = act(p, vec({2, 3}));  // x0 - x = [-2, -3]
  EXPECT_DOUBLE_EQ(u[0], 1 - 1);
  EXPECT_DOUBLE_EQ(u[1], 1 + 3);
  EXPECT_EQ(p->params(), vec({0.5, 0, 0, -1}));
  EXPECT_THROW(p->set_operating_point(vec({0}), vec({1, 1}), L), ConfigError);
}

TEST(StateFeedbackPolicy, AllZeroGainsGiveUniformRandomActions) {
  auto tree = testing::build(R"(
policy:
  type: mapping/policy/parameterized/state_feedback
  operating_state: [0]
  operating_action: [0]
  gains: [0]
  output_min: [-1]
  output_max: [3]
)", 4);
  auto* p = tree->get<Policy>("policy");
  double sum = 0, sq = 0;
  const int n = 20000;
  ActionType type;
  for (int k = 0; k < n; ++k) {
    const double u = act(p, vec({0.3}), &type)[0];
    ASSERT_GE(u, -1);
    ASSERT_LT(u, 3);
    sum += u;
    sq += u * u;
  }
  EXPECT_EQ(type, ActionType::kExploratory);
  const double mean = sum / n, var = sq / n - mean * mean;
  EXPECT_NEAR(mean, 1.0, 0.05);          // U(-1, 3): mean 1, sd 1.155, se 0.008
  EXPECT_NEAR(var, 16.0 / 12.0, 0.05);
}

TEST(StateFeedbackPolicy, RejectsWrongGainCount) {
  const std::string e = testing::build_error(R"(
policy:
  type: mapping/policy/parameterized/state_feedback
  operating_state: [0, 0]
  operating_action: [0]
  gains: [1, 2, 3]
)");
  EXPECT_NE(e.find("'gains' should have inputs x outputs = 2"), std::string::npos) << e;
}

}  // namespace
}  // namespace grl
