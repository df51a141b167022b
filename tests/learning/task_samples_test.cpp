// Sample configurations of the tasks that have no other sample: the compass walker's velocity
// tracking (vref on environment/sandbox, vrefu), the pinball regulator, the cart-double-pole
// swing-up and regulator, and predictor/multi on the pendulum. Learning these tasks takes longer
// than the test budget, so the learning samples run a few learning and greedy test episodes and
// must give finite returns inside the task's reward range; the LQR sample must bring the state
// to the goal.
#include <cmath>

#include "grl/agents/agent.h"
#include "grl/core/tree.h"
#include "grl/environments/environment.h"
#include "grl/projectors/projector.h"
#include "grl/representations/representation.h"
#include "learning/env_sample_util.h"

namespace grl::testing {
namespace {

// Test episodes of the walker last at most 2T / 0.2 + 1 = 1001 control steps (environment
// facts, section 9); vref gives 0 to 0.4 per step and -100 for the fall that ends an episode.
TEST(LearningCompassWalker, VrefSampleOnTheSandboxRuns) {
  const Vector curve =
      run_sample("cfg/compass_walker/sarsa_vref.yaml", 0, {{"experiment/trials", "22"}});
  ASSERT_EQ(curve.size(), 2);
  EXPECT_TRUE(curve.allFinite());
  EXPECT_GE(curve.minCoeff(), -100);
  EXPECT_LE(curve.maxCoeff(), 0.4 * 1001);
}

// vrefu subtracts 0.001 u^2 per step, at most 0.1 with |u| <= 10.
TEST(LearningCompassWalker, VrefuSampleRuns) {
  const Vector curve =
      run_sample("cfg/compass_walker/sarsa_vrefu.yaml", 0, {{"experiment/trials", "22"}});
  ASSERT_EQ(curve.size(), 2);
  EXPECT_TRUE(curve.allFinite());
  EXPECT_GE(curve.minCoeff(), -100 - 0.1 * 1001);
  EXPECT_LE(curve.maxCoeff(), 0.4 * 1001);
}

// 400 steps of -1/2 (5 ex^2 + ey^2) - 1/2 0.01 (ux^2 + uy^2) inside the unit square: between
// -3.01 and 0 per step.
TEST(LearningPinball, RegulatorSampleRuns) {
  const Vector curve =
      run_sample("cfg/pinball/sarsa_regulator.yaml", 0, {{"experiment/trials", "22"}});
  ASSERT_EQ(curve.size(), 2);
  EXPECT_TRUE(curve.allFinite());
  EXPECT_LE(curve.maxCoeff(), 0);
  EXPECT_GE(curve.minCoeff(), -3.01 * 400);
  // The ball starts 0.8 from the goal in both coordinates and cannot arrive at once.
  EXPECT_LT(curve.maxCoeff(), -0.5 * (5 + 1) * 0.7 * 0.7 * 20);
}

TEST(LearningCartDoublePole, SwingupSampleRuns) {
  const Vector curve =
      run_sample("cfg/cart_double_pole/sarsa_swingup.yaml", 0, {{"experiment/trials", "22"}});
  ASSERT_EQ(curve.size(), 2);
  EXPECT_TRUE(curve.allFinite());
  // Both poles hang down at the start: at least pi^2 + pi^2 of cost in the first step.
  EXPECT_LT(curve.maxCoeff(), -2 * M_PI * M_PI + 0.1);
}

// LQR on the regulator task from x = 0.2 with the poles at +-0.05 rad (test episodes start
// exactly there): the whole 200-step episode runs and the state ends at the goal.
TEST(CartDoublePoleLqr, ClosedLoopBringsBothPolesUpAndTheCartToTheCentre) {
  ConfigTree::Options options;
  options.seed = 1;
  options.seed_given = true;
  ConfigTree tree(options);
  tree.load_file(source_path("cfg/cart_double_pole/lqr.yaml"));
  tree.override_value("experiment/output", "''");
  tree.instantiate();
  auto* env = tree.get<Environment>("experiment/environment");
  auto* agent = tree.get<Agent>("experiment/test_agent");
  ASSERT_TRUE(env && agent);
  Observation obs;
  Action action;
  env->start(1, &obs);
  ASSERT_NEAR(obs.v[0], 0.2, 1e-12);
  agent->start(obs, &action);
  int steps = 0, terminal = 0;
  double ret = 0;
  while (terminal == 0) {
    double r = 0;
    const double tau = env->step(action.v, &obs, &r, &terminal);
    ret += r;
    ++steps;
    agent->step(tau, obs, r, &action);
  }
  EXPECT_EQ(terminal, 1);
  EXPECT_EQ(steps, 200);
  EXPECT_LT(obs.v.cwiseAbs().maxCoeff(), 0.02) << obs.v.transpose();
  // The first step alone costs 1/2 (0.2^2 + 2 * 0.05^2) = 0.0225.
  EXPECT_LT(ret, -0.0225);
  EXPECT_GT(ret, -10);
}

// predictor/multi with SARSA as predictor1 learns exactly as SARSA alone (predictor2 only
// watches), while predictor2's TD(lambda) learns state values of the same behaviour: from 0 to a
// clearly negative value at the start state, no lower than reward_min / (1 - gamma).
TEST(LearningPendulum, MultiPredictorLearnsLikeSarsaAndTrainsTheSecondPredictor) {
  const Vector sarsa = run_sample("cfg/pendulum/sarsa_tc.yaml", 3, {{"experiment/trials", "110"}});
  ConfigTree::Options options;
  options.seed = 3;
  options.seed_given = true;
  ConfigTree tree(options);
  tree.load_file(source_path("cfg/pendulum/multi_tc.yaml"));
  tree.override_value("experiment/output", "''");
  tree.override_value("experiment/trials", "110");
  tree.instantiate();
  const Vector multi = tree.get<Experiment>("experiment")->run();
  ASSERT_EQ(multi.size(), 10);
  ASSERT_EQ(sarsa.size(), 10);
  for (Eigen::Index i = 0; i < multi.size(); ++i) EXPECT_EQ(multi[i], sarsa[i]) << i;

  auto* projector = tree.get<Projector>("experiment/agent/predictor/predictor2/projector");
  auto* v = tree.get<Representation>("experiment/agent/predictor/predictor2/representation");
  ASSERT_TRUE(projector && v);
  Projection p;
  projector->project(Vector::Zero(2), &p);  // hanging down at rest (phi = 0): the start state
  const double v_down = v->value(p);
  EXPECT_LT(v_down, -10);
  const double reward_min = -5 * M_PI * M_PI - 0.1 * (12 * M_PI) * (12 * M_PI) - 9;
  EXPECT_GT(v_down, reward_min / (1 - 0.97));
}

}  // namespace
}  // namespace grl::testing
