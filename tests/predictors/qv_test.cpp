// predictor/qv on the chain: V by TD(lambda), Q bootstrapped from V.
#include "chain_mdp.h"

namespace grl::testing {
namespace {

const std::string kQv = rep("q") + rep("v") + R"(
predictor:
  type: predictor/qv
  alpha: 0.5
  beta: 0.25
  gamma: 0.9
  lambda: 0.5
  q_projector: pair
  q_representation: q
  v_projector: state
  v_representation: v
  trace: {type: trace/enumerated/replacing}
)";

TEST(QvPredictor, QAndVBootstrapFromTheNextStateValue) {
  Chain c(kQv);
  c.expect_distinct_tiles();
  c.set_v("v", 0, 1);
  c.set_v("v", 1, 2);
  c.set_q("q", 0, 0, 0.5);
  c.set_q("q", 1, 1, 10);  // Q(s', a') is not used
  Predictor& p = c.predictor();
  p.finalize();
  // target = 1 + 0.9*V(1) = 2.8
  p.update(transition(0, {0}, 1, 1, {1}));
  EXPECT_NEAR(c.v("v", 0), 1 + 0.25 * (2.8 - 1), 1e-12);
  EXPECT_NEAR(c.q("q", 0, 0), 0.5 + 0.5 * (2.8 - 0.5), 1e-12);

  // 1 -> absorbing, r = 3: target 3; V(1) += 0.25*(3-2), V(0) through the trace
  // += 0.25*1*0.45; Q(1,1) += 0.5*(3-10); Q(0,0) has no trace.
  p.update(transition(1, {1}, 3, 2, {}, true));
  EXPECT_NEAR(c.v("v", 1), 2.25, 1e-12);
  EXPECT_NEAR(c.v("v", 0), 1.45 + 0.25 * 0.45, 1e-12);
  EXPECT_NEAR(c.q("q", 1, 1), 10 - 3.5, 1e-12);
  EXPECT_NEAR(c.q("q", 0, 0), 1.65, 1e-12);
}

}  // namespace
}  // namespace grl::testing
