// cfg/cart_pole/sarsa_balancing.yaml learns to balance; cfg/cart_pole/sarsa.yaml learns to swing
// the pole up without running into the end of the rail.
#include "learning/env_sample_util.h"

namespace grl::testing {
namespace {

TEST(LearningCartPole, SarsaBalancesThePole) {
  const Vector curve =
      run_sample("cfg/cart_pole/sarsa_balancing.yaml", 0, {{"experiment/trials", "990"}});
  ASSERT_EQ(curve.size(), 90);
  EXPECT_TRUE(curve.allFinite());
  EXPECT_LT(curve.head(3).mean(), 40);   // a greedy start falls within a couple of seconds
  EXPECT_GT(mean_tail(curve, 10), 120);  // of at most 200 (one per 0.05 s step)
}

// cfg/cart_pole/sarsa.yaml with 2,000 learning episodes (200 greedy test episodes, one after
// every 10): the untrained greedy policy (alpha 0) runs into the end of the rail, -10930 with
// seed 1 (-10000 for the end stop plus the potential); staying hanging at rest is the best a
// policy that does not swing can do: 200 steps of -pi^2 = -1974. Within 2,000 episodes the
// greedy policy swings the pole up part of the way and stays on the rail: best test return
// -628 / -232 / -477 and 12 / 19 / 19 of the last 30 tests above -1600 with seeds 1 / 2 / 3
// (about 4 s each in the release build).
class LearningCartPoleSwingup : public ::testing::TestWithParam<int> {};

TEST_P(LearningCartPoleSwingup, SarsaSwingsUpWithin2000Episodes) {
  const Vector curve =
      run_sample("cfg/cart_pole/sarsa.yaml", GetParam(), {{"experiment/trials", "2200"}});
  ASSERT_EQ(curve.size(), 200);
  EXPECT_TRUE(curve.allFinite());
  EXPECT_LE(curve.maxCoeff(), 0);
  EXPECT_LT(curve[0], -10000);           // the first greedy policy runs into the end stop
  EXPECT_GT(curve.maxCoeff(), -1000);    // far better than hanging still (-1974)
  int good = 0;
  for (Eigen::Index i = curve.size() - 30; i < curve.size(); ++i) good += curve[i] > -1600;
  EXPECT_GE(good, 8);
}

INSTANTIATE_TEST_SUITE_P(Seeds, LearningCartPoleSwingup, ::testing::Values(1, 2, 3));

}  // namespace
}  // namespace grl::testing
