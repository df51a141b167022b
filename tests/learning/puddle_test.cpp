// cfg/puddle/sarsa.yaml learns to cross the puddle world: the return of the greedy test episodes
// (400 steps of quadratic distance cost, fixed start) improves clearly within 500 learning
// episodes.
#include "learning/env_sample_util.h"

namespace grl::testing {
namespace {

TEST(LearningPuddle, SarsaApproachesTheGoalWithin500Episodes) {
  const Vector curve = run_sample("cfg/puddle/sarsa.yaml", 0, {{"experiment/trials", "550"}});
  ASSERT_EQ(curve.size(), 50);
  EXPECT_TRUE(curve.allFinite());
  EXPECT_LT(curve.maxCoeff(), 0);
  // seed 0: first 5 tests -201 on average, last 25 -114
  EXPECT_LT(curve.head(5).mean(), -170);
  EXPECT_GT(mean_tail(curve, 25), curve.head(5).mean() + 50);
}

}  // namespace
}  // namespace grl::testing
