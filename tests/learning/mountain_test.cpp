// cfg/mountain/sarsa.yaml learns to climb the procedurally generated terrain towards the goal:
// the return of the greedy test episodes (400 steps of sqrt distance cost) improves clearly within
// 500 learning episodes.
#include "learning/env_sample_util.h"

namespace grl::testing {
namespace {

TEST(LearningMountain, SarsaApproachesTheGoalWithin500Episodes) {
  const Vector curve = run_sample("cfg/mountain/sarsa.yaml", 0, {{"experiment/trials", "550"}});
  ASSERT_EQ(curve.size(), 50);
  EXPECT_TRUE(curve.allFinite());
  EXPECT_LT(curve.maxCoeff(), 0);
  // seed 0: first 5 tests -475 on average, last 25 -375, best -196
  EXPECT_GT(mean_tail(curve, 25), curve.head(5).mean() + 50);
  EXPECT_GT(curve.maxCoeff(), -300);
}

}  // namespace
}  // namespace grl::testing
