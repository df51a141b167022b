// cfg/compass_walker/sarsa_walk.yaml learns to walk: the first greedy test falls (-100 and a few
// -1 steps), and within 200 learning episodes the greedy walker keeps walking (heel strikes give
// up to 30 each; a non-falling test episode has 1001 steps of -1 otherwise).
#include "learning/env_sample_util.h"

namespace grl::testing {
namespace {

TEST(LearningCompassWalker, SarsaLearnsToWalkWithin200Episodes) {
  const Vector curve = run_sample("cfg/compass_walker/sarsa_walk.yaml", 0,
                                  {{"experiment/runs", "1"}, {"experiment/trials", "220"}});
  ASSERT_EQ(curve.size(), 20);
  EXPECT_TRUE(curve.allFinite());
  EXPECT_LT(curve[0], 0);
  EXPECT_GT(curve.tail(18).mean(), 700);  // seed 0: 1004
  EXPECT_GT(curve.tail(18).minCoeff(), 300);  // seed 0: 570
}

}  // namespace
}  // namespace grl::testing
