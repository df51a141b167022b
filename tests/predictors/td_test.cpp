// predictor/td on the chain 0 -> 1 -> 2 -> absorbing, against values computed by hand.
#include <cmath>

#include "chain_mdp.h"

namespace grl::testing {
namespace {

const char* kTd = R"(
predictor:
  type: predictor/td
  alpha: 0.5
  gamma: 0.9
  lambda: 0.5
  projector: state
  representation: v
  trace: {type: trace/enumerated/replacing}
)";

TEST(TdPredictor, EpisodeWithTraceMatchesHandComputedValues) {
  Chain c(rep("v") + kTd);
  c.expect_distinct_tiles();
  c.set_v("v", 0, 1);
  c.set_v("v", 1, 2);
  c.set_v("v", 2, 3);
  Predictor& td = c.predictor();
  td.finalize();

  // 0 -> 1, r = 1: delta = 1 + 0.9*2 - 1 = 1.8, V(0) += 0.5*1.8. Returned before the update.
  EXPECT_NEAR(td.criticize(transition(0, {0}, 1, 1, {0})), 1.8, 1e-12);
  EXPECT_NEAR(c.v("v", 0), 1.9, 1e-12);

  // 1 -> 2, r = 0: delta = 0.9*3 - 2 = 0.7; V(1) += 0.35; V(0) (in the trace, weight 1) gets
  // 0.5*0.7*(gamma lambda = 0.45).
  EXPECT_NEAR(td.criticize(transition(1, {0}, 0, 2, {0})), 0.7, 1e-12);
  EXPECT_NEAR(c.v("v", 1), 2.35, 1e-12);
  EXPECT_NEAR(c.v("v", 0), 1.9 + 0.5 * 0.7 * 0.45, 1e-12);

  // 2 -> absorbing, r = 5: delta = 5 - 3 = 2 (no bootstrap); V(2) += 1, V(1) += 0.5*2*0.45,
  // V(0) += 0.5*2*0.45^2.
  EXPECT_NEAR(td.criticize(transition(2, {0}, 5, 0, {}, true)), 2.0, 1e-12);
  EXPECT_NEAR(c.v("v", 2), 4.0, 1e-12);
  EXPECT_NEAR(c.v("v", 1), 2.35 + 0.45, 1e-12);
  EXPECT_NEAR(c.v("v", 0), 1.9 + 0.5 * 0.7 * 0.45 + 0.5 * 2 * 0.45 * 0.45, 1e-12);
}

TEST(TdPredictor, EpisodeStartClearsTheTrace) {
  Chain c(rep("v") + kTd);
  Predictor& td = c.predictor();
  td.finalize();
  td.update(transition(0, {0}, 0, 1, {0}));  // V all 0: delta 0, but 0 joins the trace
  td.finalize();
  td.update(transition(1, {0}, 1, 2, {0}));  // delta = 1
  EXPECT_NEAR(c.v("v", 1), 0.5, 1e-12);
  EXPECT_EQ(c.v("v", 0), 0.0);  // not reached through a trace from the previous episode
}

TEST(TdPredictor, StepDurationDiscountsWithGammaAndLambdaToTheTau) {
  Chain c(rep("v") + kTd);
  c.set_v("v", 1, 2);
  Predictor& td = c.predictor();
  td.finalize();
  // tau = 2: delta = 0 + 0.9^2 * 2 - 0 = 1.62
  td.update(transition(0, {0}, 0, 1, {0}, false, 2));
  EXPECT_NEAR(c.v("v", 0), 0.5 * 1.62, 1e-12);
  // Next (tau = 3): delta = 1 + 0.9^3 * 0 - 2 = -1; V(1) += -0.5; the newest trace entry (state 0)
  // gets 0.5 * -1 * (0.9*0.5)^3.
  td.update(transition(1, {0}, 1, 2, {0}, false, 3));
  EXPECT_NEAR(c.v("v", 1), 2 - 0.5, 1e-12);
  EXPECT_NEAR(c.v("v", 0), 0.5 * 1.62 - 0.5 * 0.45 * 0.45 * 0.45, 1e-12);
  // Then an absorbing step from 2, r = 1: delta = 1 - V(2) = 1;
  // entry 1 (weight 1) gets 0.5*1*0.45; entry 0 has weight (0.45)^3 (the decay
  // of the entry added after it) and gets 0.5*1*0.45^3*0.45.
  td.update(transition(2, {0}, 1, 0, {}, true, 1));
  EXPECT_NEAR(c.v("v", 2), 0.5, 1e-12);
  EXPECT_NEAR(c.v("v", 1), 2 - 0.5 + 0.5 * 0.45, 1e-12);
  EXPECT_NEAR(c.v("v", 0), 0.5 * 1.62 - 0.5 * std::pow(0.45, 3) + 0.5 * std::pow(0.45, 4), 1e-12);
}

TEST(TdPredictor, LambdaWithoutTraceIsAConfigurationError) {
  EXPECT_NE(
      build_error(
          chain_yaml() + rep("v") +
          "predictor: {type: predictor/td, lambda: 0.5, projector: state, representation: v}\n")
          .find("no trace"),
      std::string::npos);
}

}  // namespace
}  // namespace grl::testing
