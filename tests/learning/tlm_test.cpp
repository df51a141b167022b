// cfg/tlm/sarsa.yaml learns to bring both links of the two-link manipulator to alpha = 0 and hold
// them there. Every episode (tests too) starts at a uniformly random configuration, so single
// test returns are noisy and the test compares means over 50 greedy test episodes: the
// untrained greedy policy (alpha 0) averages -377 over 20 tests with seed 1, the first 50 tests
// (after 10 to 500 learning episodes) -390 / -379 / -401, and the last 50 (after 2,510 to 3,000)
// -87 / -122 / -124 with seeds 1 / 2 / 3 (about 6 s each in the release build). The sample's
// 1,000 episodes are too few for this (the mean is still about -300 there).
#include <numeric>

#include "learning/env_sample_util.h"

namespace grl::testing {
namespace {

class LearningTlm : public ::testing::TestWithParam<int> {};

TEST_P(LearningTlm, SarsaHoldsTheLinksAtZeroAfter3000Episodes) {
  const Vector curve = run_sample("cfg/tlm/sarsa.yaml", GetParam(), {{"experiment/trials", "3300"}});
  ASSERT_EQ(curve.size(), 300);
  EXPECT_TRUE(curve.allFinite());
  EXPECT_LE(curve.maxCoeff(), 0);
  EXPECT_LT(curve.head(50).mean(), -300);
  EXPECT_GT(mean_tail(curve, 50), -180);
}

INSTANTIATE_TEST_SUITE_P(Seeds, LearningTlm, ::testing::Values(1, 2, 3));

}  // namespace
}  // namespace grl::testing
