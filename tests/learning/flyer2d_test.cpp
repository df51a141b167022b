// cfg/flyer2d/sarsa.yaml learns to keep the flyer in the box |x|, |y| < 1, where leaving the box
// ends the episode (a timeout, not absorbing). The test return does not measure this: an early
// exit also ends the stream of negative rewards (a greedy policy that leaves after 14 steps
// returns about -12, one that stays for the 60 steps about -10), so the test checks the length of
// the greedy test episodes. Untrained (alpha 0), seed 1: 18.9 steps on average over 20 tests;
// the first 10 tests (after up to 100 learning episodes) last 21 / 23 / 19 steps, the last 50
// (after 2,510 to 3,000 episodes) 48.0 / 47.6 / 48.3 with seeds 1 / 2 / 3 (about 4 s each in the
// release build).
#include "learning/env_sample_util.h"

namespace grl::testing {
namespace {

class LearningFlyer2d : public ::testing::TestWithParam<int> {};

TEST_P(LearningFlyer2d, SarsaKeepsTheFlyerInTheBoxLonger) {
  const int seed = GetParam();
  const auto rows = run_sample_rows("cfg/flyer2d/sarsa.yaml", seed, {{"experiment/trials", "3300"}},
                                    "flyer2d-seed" + std::to_string(seed));
  ASSERT_EQ(rows.size(), 300u);
  double first = 0, last = 0;
  for (size_t i = 0; i < rows.size(); ++i) {
    ASSERT_GE(rows[i].size(), 4u);
    EXPECT_TRUE(std::isfinite(rows[i][2]));
    EXPECT_LE(rows[i][2], 0);
    EXPECT_GE(rows[i][3], 1);
    EXPECT_LE(rows[i][3], 60);  // 2.99 s of 0.05 s steps
    if (i < 10) first += rows[i][3] / 10;
    if (i >= rows.size() - 50) last += rows[i][3] / 50;
  }
  EXPECT_LT(first, 30);
  EXPECT_GT(last, 40);
}

INSTANTIATE_TEST_SUITE_P(Seeds, LearningFlyer2d, ::testing::Values(1, 2, 3));

}  // namespace
}  // namespace grl::testing
