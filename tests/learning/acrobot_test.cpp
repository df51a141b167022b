// cfg/acrobot/sarsa_balancing.yaml learns to balance the acrobot: the greedy policy of the first
// tests falls within about 10 steps (reward 1 per step before the fall, at most 401 in 20 s);
// after 500 learning episodes it balances several times longer.
#include "learning/env_sample_util.h"

namespace grl::testing {
namespace {

TEST(LearningAcrobot, SarsaBalancesLongerAfter500Episodes) {
  const Vector curve =
      run_sample("cfg/acrobot/sarsa_balancing.yaml", 0, {{"experiment/trials", "550"}});
  ASSERT_EQ(curve.size(), 50);
  EXPECT_TRUE(curve.allFinite());
  EXPECT_GE(curve.minCoeff(), 0);
  EXPECT_LE(curve.maxCoeff(), 401);
  EXPECT_LT(curve.head(5).mean(), 12);
  EXPECT_GT(mean_tail(curve, 25), 25);  // seed 0: 33
  EXPECT_GT(curve.maxCoeff(), 40);      // seed 0: 58
}

}  // namespace
}  // namespace grl::testing
