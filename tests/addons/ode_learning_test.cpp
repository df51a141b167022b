// cfg/ode/pendulum_sarsa_tc.yaml: SARSA(lambda) with tile coding learns the swing-up on the ODE
// pendulum scene as it does on dynamics/pendulum (cfg/ode/cart_pole_sarsa_tc.yaml is tested in
// tests/learning/ode_cart_pole_test.cpp). Skipped when the ode add-on is not built.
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

}  // namespace
}  // namespace grl
