// cfg/ode/cart_pole_sarsa_tc.yaml (the cart-pole swing-up agent on the ODE cart-pole scene)
// learns to swing the pole up on the rail within 300 episodes (30 greedy tests). The untrained
// greedy policy (alpha 0, seed 1) runs into the end of the rail: -10930; staying hanging at rest
// is the best a policy that does not swing can do: 200 steps of -pi^2 = -1974 (some early tests
// do exactly that). Best of the 30 tests -1321 / -973 with seeds 1 / 2, and 4 / 4 tests above
// -1700. The ODE scene costs about 0.2 ms per step, so 300 episodes take about 12 s each in the
// release build (the sample's 1,000 would take 45 s). Skipped without the ode add-on.
#include "grl/core/configurable.h"
#include "learning/env_sample_util.h"

namespace grl::testing {
namespace {

class LearningOdeCartPole : public ::testing::TestWithParam<int> {};

TEST_P(LearningOdeCartPole, SarsaSwingsThePoleUpWithin300Episodes) {
  if (Registry::instance().find("environment/ode") == nullptr)
    GTEST_SKIP() << "the ode add-on is not built (install libode-dev)";
  const Vector curve =
      run_sample("cfg/ode/cart_pole_sarsa_tc.yaml", GetParam(), {{"experiment/trials", "330"}});
  ASSERT_EQ(curve.size(), 30);
  EXPECT_TRUE(curve.allFinite());
  const double potential_min = -2 * 2.4 * 2.4 - 0.1 * 10 * 10 - M_PI * M_PI - 0.1 * 25 * M_PI * M_PI;
  EXPECT_GT(curve.minCoeff(), 200 * 2 * potential_min - 10000);
  EXPECT_LE(curve.maxCoeff(), 0);
  EXPECT_GT(curve.maxCoeff(), -1450);
  int good = 0;
  for (Eigen::Index i = 0; i < curve.size(); ++i) good += curve[i] > -1700;
  EXPECT_GE(good, 2);
}

INSTANTIATE_TEST_SUITE_P(Seeds, LearningOdeCartPole, ::testing::Values(1, 2));

}  // namespace
}  // namespace grl::testing
