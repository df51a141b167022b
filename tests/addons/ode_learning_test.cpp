// cfg/ode/pendulum_sarsa_tc.yaml: SARSA(lambda) with tile coding learns the swing-up on the ODE
// pendulum scene as it does on dynamics/pendulum (cfg/ode/cart_pole_sarsa_tc.yaml is tested in
// tests/learning/ode_cart_pole_test.cpp); cfg/ode/pendulum_random.yaml, its random baseline,
// does not. Skipped when the ode add-on is not built.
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

// The random baseline stays near the bottom. 3 V give at most (K/R) 3 = 0.0169 N m, less than
// the gravity torque m g l = 0.0227 N m, and random voltages do not pump, so no episode comes
// near the -3000 that SARSA's first episodes stay below (learned: above -1400). Hanging still
// costs 5 pi^2 = 49.3 per step, plus E[u^2] = 3 for voltages uniform in [-3, 3] and the small rate
// term: about -5235 per 100-step episode, less where the swing lifts the pole.
TEST(OdeLearning, RandomBaselineStaysNearTheBottom) {
  if (Registry::instance().find("environment/ode") == nullptr)
    GTEST_SKIP() << "the ode add-on is not built (install libode-dev)";
  const std::string dir = testing::temp_dir("ode_random");
  const Vector curve = learn("cfg/ode/pendulum_random.yaml", 20, dir + "/random");
  ASSERT_EQ(curve.size(), 20);
  for (Eigen::Index i = 0; i < curve.size(); ++i) {
    EXPECT_LT(curve[i], -3000) << i;  // SARSA's first episodes; learned: above -1400
    EXPECT_GT(curve[i], -5300) << i;
  }
  // A fixed action would give the same return every episode (no randomize draw acts on the
  // pendulum scene's start); random voltages give different ones.
  EXPECT_GT(curve.maxCoeff() - curve.minCoeff(), 100);
}

}  // namespace
}  // namespace grl
