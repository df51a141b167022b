// predictor/ggq on the chain: Greedy-GQ's two updates with a greedy target policy.
#include "chain_mdp.h"

namespace grl::testing {
namespace {

const std::string kGgq = rep("qw", 2) + R"(
target:
  type: mapping/policy/value/q
  discretizer: actions
  projector: pair
  representation: qw
  sampler: {type: sampler/greedy}
predictor:
  type: predictor/ggq
  alpha: 0.5
  eta: 0.5
  gamma: 0.9
  projector: pair
  representation: qw
  policy: target
)";

TEST(GgqPredictor, UpdatesThetaWithTheGradientCorrectionAndTheSecondaryWeights) {
  Chain c(kGgq);
  c.expect_distinct_tiles();
  c.set_q("qw", 0, 0, 1);
  c.set_q("qw", 0, 0, 0.2, 1);  // w'phi(0, 0)
  c.set_q("qw", 1, 0, 2);
  c.set_q("qw", 1, 1, 3);
  Predictor& p = c.predictor();
  // greedy at 1 is action 1: delta = 1 + 0.9*3 - 1 = 2.7 (the behaviour's next action 0 is ignored)
  p.update(transition(0, {0}, 1, 1, {0}));
  EXPECT_NEAR(c.q("qw", 0, 0), 1 + 0.5 * 2.7, 1e-12);
  EXPECT_NEAR(c.q("qw", 0, 0, 1), 0.2 + 0.5 * 0.5 * (2.7 - 0.2), 1e-12);
  // correction: -alpha gamma (w'phi) phi(s', greedy)
  EXPECT_NEAR(c.q("qw", 1, 1), 3 - 0.5 * 0.9 * 0.2, 1e-12);
  EXPECT_EQ(c.q("qw", 1, 0), 2.0);
  EXPECT_EQ(c.q("qw", 1, 1, 1), 0.0);
}

TEST(GgqPredictor, CorrectionIsSharedAmongTiedGreedyActions) {
  Chain c(kGgq);
  c.set_q("qw", 0, 0, 0.4, 1);
  c.set_q("qw", 1, 0, 2);
  c.set_q("qw", 1, 1, 2);
  Predictor& p = c.predictor();
  p.update(transition(0, {0}, 0, 1, {0}));  // delta = 0.9*2 - 0 = 1.8
  EXPECT_NEAR(c.q("qw", 0, 0), 0.9, 1e-12);
  EXPECT_NEAR(c.q("qw", 1, 0), 2 - 0.5 * 0.9 * 0.4 * 0.5, 1e-12);
  EXPECT_NEAR(c.q("qw", 1, 1), 2 - 0.5 * 0.9 * 0.4 * 0.5, 1e-12);
}

TEST(GgqPredictor, AbsorbingTransitionHasNoCorrection) {
  Chain c(kGgq);
  c.set_q("qw", 0, 0, 0.4, 1);
  c.set_q("qw", 1, 0, 2);
  Predictor& p = c.predictor();
  p.update(transition(0, {0}, 1, 1, {}, true));  // delta = 1
  EXPECT_NEAR(c.q("qw", 0, 0), 0.5, 1e-12);
  EXPECT_NEAR(c.q("qw", 0, 0, 1), 0.4 + 0.25 * (1 - 0.4), 1e-12);
  EXPECT_EQ(c.q("qw", 1, 0), 2.0);
}

TEST(GgqPredictor, NeedsTwoOutputs) {
  EXPECT_NE(build_error(chain_yaml() + rep("q") + R"(
target: {type: mapping/policy/value/q, discretizer: actions, projector: pair, representation: q, sampler: {type: sampler/greedy}}
predictor: {type: predictor/ggq, projector: pair, representation: q, policy: target}
)")
                .find("outputs: 2"),
            std::string::npos);
}

}  // namespace
}  // namespace grl::testing
