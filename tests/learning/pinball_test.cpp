// cfg/pinball/sarsa.yaml (softmax exploration, as in the reference) learns to steer the ball
// around both blocks to the goal: the greedy test episodes time out (-200) for a long time, and
// within 2,000 learning episodes they start reaching the goal (reward 100 there, -1 per step).
#include "learning/env_sample_util.h"

namespace grl::testing {
namespace {

TEST(LearningPinball, SarsaReachesTheGoalWithin2000Episodes) {
  const Vector curve = run_sample("cfg/pinball/sarsa.yaml", 0, {{"experiment/trials", "2200"}});
  ASSERT_EQ(curve.size(), 200);
  EXPECT_TRUE(curve.allFinite());
  EXPECT_GE(curve.minCoeff(), -200);
  EXPECT_LE(curve.maxCoeff(), 100);
  EXPECT_EQ(curve.head(20).maxCoeff(), -200);  // no early success
  int successes = 0;
  for (Eigen::Index i = curve.size() - 40; i < curve.size(); ++i) successes += curve[i] > -200;
  EXPECT_GE(successes, 5);           // seed 0: 11 of the last 40
  EXPECT_GT(curve.maxCoeff(), -60);  // seed 0: -21
}

}  // namespace
}  // namespace grl::testing
