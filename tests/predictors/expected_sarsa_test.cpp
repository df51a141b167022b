// predictor/expected_sarsa on the chain: the target averages Q(s', .) over the epsilon-greedy
// policy.
#include "chain_mdp.h"

namespace grl::testing {
namespace {

std::string config(double lambda) {
  return rep("q") + R"(
policy:
  type: mapping/policy/value/q
  discretizer: actions
  projector: pair
  representation: q
  sampler: {type: sampler/epsilon_greedy, epsilon: [0.2]}
predictor:
  type: predictor/expected_sarsa
  alpha: 0.5
  gamma: 0.9
  lambda: )" +
         std::to_string(lambda) + R"(
  projector: pair
  representation: q
  policy: policy
  trace: {type: trace/enumerated/replacing}
)";
}

TEST(ExpectedSarsaPredictor, TargetIsTheExpectationUnderTheEpsilonGreedyPolicy) {
  Chain c(config(0));
  c.expect_distinct_tiles();
  c.set_q("q", 0, 0, 0.5);
  c.set_q("q", 1, 0, 1);
  c.set_q("q", 1, 1, 3);
  Predictor& p = c.predictor();
  p.finalize();
  // pi(.|1) = [0.2/2, 0.8 + 0.2/2] = [0.1, 0.9]; E Q(1, .) = 0.1*1 + 0.9*3 = 2.8.
  // The sampled next action (0) does not matter.
  p.update(transition(0, {0}, 1, 1, {0}));
  const double delta = 1 + 0.9 * 2.8 - 0.5;
  EXPECT_NEAR(c.q("q", 0, 0), 0.5 + 0.5 * delta, 1e-12);
  EXPECT_EQ(c.q("q", 0, 1), 0.0);
  EXPECT_EQ(c.q("q", 1, 0), 1.0);
}

TEST(ExpectedSarsaPredictor, AbsorbingTransitionTargetsTheReward) {
  Chain c(config(0));
  c.set_q("q", 2, 1, 4);
  c.set_q("q", 0, 0, 7);  // would be bootstrapped from if the step were not absorbing
  Predictor& p = c.predictor();
  p.update(transition(2, {1}, -1, 0, {}, true));
  EXPECT_NEAR(c.q("q", 2, 1), 4 + 0.5 * (-1 - 4), 1e-12);
}

TEST(ExpectedSarsaPredictor, TraceCarriesTheErrorBack) {
  Chain c(config(0.5));
  Predictor& p = c.predictor();
  p.finalize();
  p.update(transition(0, {1}, 0, 1, {0}));  // all zero: delta 0
  p.update(transition(1, {0}, 2, 2, {1}));  // delta = 2
  EXPECT_NEAR(c.q("q", 1, 0), 1.0, 1e-12);
  EXPECT_NEAR(c.q("q", 0, 1), 0.5 * 2 * 0.45, 1e-12);
}

}  // namespace
}  // namespace grl::testing
