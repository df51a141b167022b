// cfg/ode/pendulum_sarsa_tc.yaml: SARSA(lambda) with tile coding learns the swing-up on the ODE
// pendulum scene as it does on dynamics/pendulum; cfg/ode/cart_pole_sarsa_tc.yaml runs the
// cart-pole swing-up agent on the ODE cart-pole scene. Skipped when the ode add-on is not built.
#include <gtest/gtest.h>

#include <cmath>

#include "grl/core/configurable.h"
#include "grl/core/tree.h"
#include "grl/experiments/experiment.h"
#include "support/test_util.h"

namespace grl {
namespace {

Vector learn(const std::string& config, int trials, const std::string& output) {
  ConfigTree tree;
  tree.load_file(testing::source_path(config));
  tree.override_value("experiment/trials", std::to_string(trials));
  tree.override_value("experiment/output", output);
  tree.instantiate();
  return tree.get<Experiment>("experiment")->run();
}

// One run of 300 episodes: the reference experiment on dynamics/pendulum reaches about -860 by
// then (environment facts, section 1); on the ODE scene it must get close.
TEST(OdeLearning, SarsaLearnsThePendulumSceneSwingup) {
  if (Registry::instance().find("environment/ode") == nullptr)
    GTEST_SKIP() << "the ode add-on is not built (install libode-dev)";
  const std::string dir = testing::temp_dir("ode_learning");
  const Vector curve = learn("cfg/ode/pendulum_sarsa_tc.yaml", 300, dir + "/ode");
  ASSERT_GE(curve.size(), 20);
  EXPECT_LT(curve[0], -3000);  // at first it stays hanging down
  // Seed 0 gives a mean of -1051 over the last 10 test episodes and a best of -874.
  EXPECT_GT(curve.tail(10).mean(), -1400);
  EXPECT_GT(curve.tail(10).maxCoeff(), -1000);
}

// A few learning and greedy test episodes of 200 steps: finite returns of the swing-up reward
// (potential <= 0, -10000 once for leaving the rail), the first test still hanging down.
TEST(OdeLearning, CartPoleSceneSwingupSampleRuns) {
  if (Registry::instance().find("environment/ode") == nullptr)
    GTEST_SKIP() << "the ode add-on is not built (install libode-dev)";
  const std::string dir = testing::temp_dir("ode_cart_pole_learning");
  const Vector curve = learn("cfg/ode/cart_pole_sarsa_tc.yaml", 22, dir + "/ode");
  ASSERT_EQ(curve.size(), 2);
  EXPECT_TRUE(curve.allFinite());
  EXPECT_LT(curve.maxCoeff(), -M_PI * M_PI);
  const double potential_min = -2 * 2.4 * 2.4 - 0.1 * 10 * 10 - M_PI * M_PI - 0.1 * 25 * M_PI * M_PI;
  EXPECT_GT(curve.minCoeff(), 200 * 2 * potential_min - 10000);
}

}  // namespace
}  // namespace grl
