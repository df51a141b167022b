// cfg/windy/sarsa.yaml: tabular SARSA finds short routes through the windy gridworld.
#include "learning/env_sample_util.h"

namespace grl::testing {
namespace {

TEST(LearningWindy, SarsaReachesTheGoalInFewSteps) {
  const Vector curve = run_sample("cfg/windy/sarsa.yaml", 0, {});
  ASSERT_EQ(curve.size(), 200);  // every episode is reported
  EXPECT_TRUE(curve.allFinite());
  EXPECT_LT(curve[0], -300);             // the first episode wanders
  EXPECT_GT(mean_tail(curve, 20), -70);  // epsilon-greedy episodes near the 15-step optimum
  EXPECT_LE(curve.maxCoeff(), -15);      // no route is shorter than the optimum
}

}  // namespace
}  // namespace grl::testing
