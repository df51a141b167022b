// cfg/cart_pole/sarsa_balancing.yaml learns to balance; cfg/cart_pole/sarsa.yaml (swing-up, long
// to learn) runs with finite results.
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

TEST(LearningCartPole, SwingupSampleRuns) {
  const Vector curve = run_sample("cfg/cart_pole/sarsa.yaml", 0, {{"experiment/trials", "33"}});
  ASSERT_EQ(curve.size(), 3);
  EXPECT_TRUE(curve.allFinite());
  EXPECT_LE(curve.maxCoeff(), 0);
}

}  // namespace
}  // namespace grl::testing
