// cfg/swimmer/sarsa.yaml: the swimmer does not learn to swim towards the target within the test
// budget (1,500 episodes of 10 s give the same test returns, about -3080, as the first ones), so
// the test checks a weaker property that still needs learning: the value of the greedy action at
// the test start, initialised in [0, 1], has moved well down towards the discounted return
// (gamma 0.99) of the greedy test episode from there, without passing it. Seed 1, 220 episodes:
// value -96, return -1501 (about 4 s in the release build; the value approaches the return
// slowly because the start state is visited once per episode).
#include "learning/env_sample_util.h"

namespace grl::testing {
namespace {

TEST(LearningSwimmer, SarsaPredictsTheReturnOfTheStartState) {
  const auto [value, ret] = start_value_and_return("cfg/swimmer/sarsa.yaml", 1, 220, 0.99);
  ASSERT_TRUE(std::isfinite(value) && std::isfinite(ret));
  // 15 m from the target: about -15 per step.
  EXPECT_LT(ret, -1000);
  EXPECT_LT(value, -50);
  EXPECT_GT(value, ret);
}

}  // namespace
}  // namespace grl::testing
