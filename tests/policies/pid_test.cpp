// mapping/policy/parameterized/pid and pidt: hand-computed actions, gain layout, integration
// limits, output clipping, episode resets and system parameters.
#include <gtest/gtest.h>

#include "grl/policies/policy.h"
#include "policies/fakes.h"
#include "support/test_util.h"

namespace grl {
namespace {

using testing::vec;

Vector act(Policy* p, double time, const Vector& x) {
  Observation obs;
  obs.v = x;
  Action a;
  p->act(time, obs, &a);
  return a.v;
}

TEST(PidPolicy, HandComputedActionsWithIntegrationLimit) {
  auto tree = testing::build(R"(
policy:
  type: mapping/policy/parameterized/pid
  setpoint: [1, 0]
  outputs: 1
  p: [2, 0.5]
  i: [0.1, 0.2]
  d: [1, 0]
  il: [0.25, 100]
)");
  auto* pid = tree->get<Policy>("policy");
  // t=0: e = [1, 0]; I = [min(1, 0.25), 0]; u = 2*1 + 0.1*0.25 (no D term at the start).
  EXPECT_NEAR(act(pid, 0, vec({0, 0}))[0], 2.025, 1e-12);
  // t=1: e = [0.5, -1]; I = [0.25 (limited), -1]; D = 1*(0.5 - 1).
  EXPECT_NEAR(act(pid, 1, vec({0.5, 1}))[0], 2 * 0.5 + 0.5 * -1 + 0.1 * 0.25 + 0.2 * -1 + 1 * (0.5 - 1), 1e-12);
  // t=2: e = [1, -2]; I = [0.25, -3]; D = 1*(1 - 0.5).
  EXPECT_NEAR(act(pid, 2, vec({0, 2}))[0], 2 * 1 + 0.5 * -2 + 0.1 * 0.25 + 0.2 * -3 + 1 * 0.5, 1e-12);
  // A new episode clears the integrators and the previous error.
  EXPECT_NEAR(act(pid, 0, vec({0, 0}))[0], 2.025, 1e-12);
}

TEST(PidPolicy, GainLayoutIsOutputMajor) {
  auto tree = testing::build(R"(
policy:
  type: mapping/policy/parameterized/pid
  setpoint: [0, 0]
  outputs: 2
  p: [1, 2, 3, 4]
)");
  const Vector u = act(tree->get<Policy>("policy"), 0, vec({-1, -10}));  // e = [1, 10]
  ASSERT_EQ(u.size(), 2);
  EXPECT_DOUBLE_EQ(u[0], 1 * 1 + 2 * 10);
  EXPECT_DOUBLE_EQ(u[1], 3 * 1 + 4 * 10);
}

TEST(PidPolicy, IntegralTermSaturatesAtTheLimit) {
  auto tree = testing::build(R"(
policy:
  type: mapping/policy/parameterized/pid
  setpoint: [1]
  i: [0.5]
  il: [3]
)");
  auto* pid = tree->get<Policy>("policy");
  double u = 0;
  for (int t = 0; t < 20; ++t) {
    u = act(pid, t, vec({0}))[0];  // constant error 1
    EXPECT_NEAR(u, 0.5 * std::min(t + 1.0, 3.0), 1e-12) << t;
  }
  // Negative errors wind it down and saturate at -il.
  for (int t = 20; t < 40; ++t) u = act(pid, t, vec({2}))[0];
  EXPECT_NEAR(u, -1.5, 1e-12);
}

TEST(PidPolicy, OutputIsClippedToTheActionRange) {
  auto tree = testing::build(R"(
policy:
  type: mapping/policy/parameterized/pid
  setpoint: [0]
  p: [10]
  action_min: [-2]
  action_max: [3]
)");
  auto* pid = tree->get<Policy>("policy");
  EXPECT_DOUBLE_EQ(act(pid, 0, vec({-1}))[0], 3);
  EXPECT_DOUBLE_EQ(act(pid, 0, vec({1}))[0], -2);
  EXPECT_DOUBLE_EQ(act(pid, 0, vec({0.1}))[0], -1);
}

TEST(PidPolicy, OutputsAndLimitsDefaultToTheTasksValues) {
  auto tree = testing::build(R"(
task:
  type: task/pendulum/swingup
policy:
  type: mapping/policy/parameterized/pid
  setpoint: [3.14159, 0]
  p: [100, 0]
)");
  auto* pid = tree->get<Policy>("policy");
  const Vector u = act(pid, 0, vec({0, 0}));
  ASSERT_EQ(u.size(), 1);  // outputs = task action_dims
  EXPECT_DOUBLE_EQ(u[0], 3);  // clipped to the pendulum's 3 V
}

TEST(PidPolicy, ParamsAreTheGainsAndCanBeSet) {
  auto tree = testing::build(R"(
policy:
  type: mapping/policy/parameterized/pid
  setpoint: [0, 0]
  p: [1, 2]
  i: [3, 4]
  d: [5, 6]
)");
  auto* pid = tree->get<ParameterizedPolicy>("policy");
  ASSERT_NE(pid, nullptr);
  EXPECT_EQ(pid->size(), 6u);
  EXPECT_EQ(pid->params(), vec({1, 2, 3, 4, 5, 6}));
  pid->set_params(vec({1, 0, 0, 0, 0, 0}));
  EXPECT_DOUBLE_EQ(act(pid, 0, vec({-2, -7}))[0], 2 + 0);  // only p_1 remains
  EXPECT_THROW(pid->set_params(vec({1})), ConfigError);
}

TEST(PidPolicy, RejectsWrongGainSizes) {
  const std::string e = testing::build_error(R"(
policy:
  type: mapping/policy/parameterized/pid
  setpoint: [0, 0]
  p: [1, 2, 3]
)");
  EXPECT_NE(e.find("'p' should have outputs x inputs = 2"), std::string::npos) << e;
  EXPECT_NE(e.find("policy"), std::string::npos) << e;
}

TEST(PidtPolicy, TracksTheSetpointGivenByTheTrajectory) {
  auto tree = testing::build(R"(
trajectory:
  type: mapping/policy/parameterized/state_feedback
  operating_state: [0]
  operating_action: [0]
  gains: [-2]
policy:
  type: mapping/policy/parameterized/pidt
  trajectory: trajectory
  inputs: 1
  outputs: 1
  p: [1]
  d: [0.5]
)");
  // The "trajectory" maps time t to the setpoint 2t.
  auto* pidt = tree->get<Policy>("policy");
  EXPECT_DOUBLE_EQ(act(pidt, 0, vec({1}))[0], 1 * (0 - 1));
  // t = 1.5: setpoint 3, e = 2; D = 0.5 (2 - (-1)).
  EXPECT_DOUBLE_EQ(act(pidt, 1.5, vec({1}))[0], 2 + 0.5 * 3);
}

}  // namespace
}  // namespace grl
