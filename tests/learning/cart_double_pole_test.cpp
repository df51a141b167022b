// cfg/cart_double_pole/sarsa.yaml (optimistic initialisation) improves its balancing time:
// 100-step episodes with at most 6.2 reward per step; the reference needs far longer runs to
// balance for the whole episode, so the test checks a clear improvement within 1,000 episodes.
#include "learning/env_sample_util.h"

namespace grl::testing {
namespace {

TEST(LearningCartDoublePole, SarsaBalancesLongerWithin1000Episodes) {
  const Vector curve =
      run_sample("cfg/cart_double_pole/sarsa.yaml", 0, {{"experiment/trials", "1100"}});
  ASSERT_EQ(curve.size(), 100);
  EXPECT_TRUE(curve.allFinite());
  EXPECT_GE(curve.minCoeff(), 0);
  EXPECT_LE(curve.maxCoeff(), 6.2 * 100);
  // seed 0: first 10 tests 129 on average, last 25 187, best 287
  EXPECT_GT(mean_tail(curve, 25), curve.head(10).mean() + 30);
  EXPECT_GT(curve.maxCoeff(), 220);
}

}  // namespace
}  // namespace grl::testing
