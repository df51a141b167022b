// predictor/advantage on the chain: target = V(s) + (r + gamma V(s') - V(s)) / kappa, V = max A.
#include "chain_mdp.h"

namespace grl::testing {
namespace {

std::string config(double kappa, double lambda = 0) {
  return rep("a") + R"(
predictor:
  type: predictor/advantage
  alpha: 0.5
  gamma: 0.9
  lambda: )" +
         std::to_string(lambda) + R"(
  kappa: )" +
         std::to_string(kappa) + R"(
  discretizer: actions
  projector: pair
  representation: a
  trace: {type: trace/enumerated/replacing}
)";
}

void fill(Chain& c) {
  c.set_q("a", 0, 0, 1);
  c.set_q("a", 0, 1, 2);
  c.set_q("a", 1, 0, 4);
  c.set_q("a", 1, 1, 3);
}

TEST(AdvantagePredictor, ScalesTheTemporalDifferenceByOneOverKappa) {
  Chain c(config(0.5));
  c.expect_distinct_tiles();
  fill(c);
  Predictor& p = c.predictor();
  // V(0) = 2, V(1) = 4: target = 2 + (1 + 0.9*4 - 2)/0.5 = 7.2; delta = 7.2 - A(0,0) = 6.2.
  p.update(transition(0, {0}, 1, 1, {1}));
  EXPECT_NEAR(c.q("a", 0, 0), 1 + 0.5 * 6.2, 1e-12);
  EXPECT_EQ(c.q("a", 0, 1), 2.0);
}

TEST(AdvantagePredictor, KappaOneIsQLearning) {
  Chain c(config(1));
  fill(c);
  Predictor& p = c.predictor();
  // target = 1 + 0.9 * max(4, 3), whatever the next action
  p.update(transition(0, {1}, 1, 1, {1}));
  EXPECT_NEAR(c.q("a", 0, 1), 2 + 0.5 * (1 + 3.6 - 2), 1e-12);
}

TEST(AdvantagePredictor, AbsorbingStateHasNoValue) {
  Chain c(config(0.5));
  fill(c);
  Predictor& p = c.predictor();
  // target = 2 + (-1 - 2)/0.5 = -4; delta = -4 - 1
  p.update(transition(0, {0}, -1, 1, {}, true));
  EXPECT_NEAR(c.q("a", 0, 0), 1 + 0.5 * -5, 1e-12);
}

}  // namespace
}  // namespace grl::testing
