// Sample configurations of the tasks that have no other sample: the compass walker's velocity
// tracking (vref on environment/sandbox, vrefu), the pinball regulator, the cart-double-pole
// swing-up and regulator, and predictor/multi on the pendulum. Each learning sample must learn
// (thresholds measured against the untrained policy, stated at each test); the LQR sample must
// bring the state to the goal.
#include <cmath>
#include <tuple>

#include "grl/agents/agent.h"
#include "grl/core/tree.h"
#include "grl/environments/environment.h"
#include "grl/projectors/projector.h"
#include "grl/representations/representation.h"
#include "learning/env_sample_util.h"

namespace grl::testing {
namespace {

// Compass walker velocity tracking (cfg/compass_walker/sarsa_vref.yaml on environment/sandbox,
// sarsa_vrefu.yaml on environment/modeled) with 6,000 learning episodes instead of the samples'
// 2,000 (600 greedy tests): test episodes last at most 2T / 0.2 + 1 = 1001 control steps
// (environment facts, section 9); vref gives 0 to 0.4 per step and -100 for the fall that ends
// an episode, so a walker that falls scores at most -100 + 0.4 steps, and a return above 100
// needs hundreds of steps of walking near the reference velocity. Untrained (alpha 0, seed 1):
// -98.4 (falls within 5 steps). The walker starts to walk after about 4,500 episodes; seed 1:
// vref best test 394, mean of the last 100 tests 79; vrefu best 374, mean -0.1; seed 2: best
// 177 and 372, means -45 and 1.5 (each run about 8-10 s in the release build; the first 100
// tests average -96 to -98).
class LearningCompassWalkerVelocity
    : public ::testing::TestWithParam<std::tuple<const char*, int>> {};

TEST_P(LearningCompassWalkerVelocity, SarsaWalksNearTheReferenceVelocity) {
  const auto [cfg, seed] = GetParam();
  const Vector curve = run_sample(cfg, seed, {{"experiment/trials", "6600"}});
  ASSERT_EQ(curve.size(), 600);
  EXPECT_TRUE(curve.allFinite());
  EXPECT_GE(curve.minCoeff(), -100 - 0.1 * 1001);
  EXPECT_LE(curve.maxCoeff(), 0.4 * 1001);
  EXPECT_LT(curve.head(100).mean(), -90);
  EXPECT_GT(curve.maxCoeff(), 100);
  EXPECT_GT(mean_tail(curve, 100), -80);
}

INSTANTIATE_TEST_SUITE_P(
    Samples, LearningCompassWalkerVelocity,
    ::testing::Combine(::testing::Values("cfg/compass_walker/sarsa_vref.yaml",
                                         "cfg/compass_walker/sarsa_vrefu.yaml"),
                       ::testing::Values(1, 2)));

// cfg/pinball/sarsa_regulator.yaml with 500 learning episodes (50 greedy tests): 400 steps of
// -1/2 (5 ex^2 + ey^2) - 1/2 0.01 (ux^2 + uy^2) inside the unit square, between -3.01 and 0 per
// step. Staying at the start (0.8 from the goal in both coordinates) costs 1.92 per step, -768
// per episode; the untrained greedy policy (alpha 0, seed 1) returns -872. Mean of the first 10
// tests -570 / -654 / -602, of the last 10 -385 / -366 / -392 with seeds 1 / 2 / 3 (best -163,
// -222, -164; about 5 s each in the release build).
class LearningPinballRegulator : public ::testing::TestWithParam<int> {};

TEST_P(LearningPinballRegulator, SarsaBringsTheBallCloserToTheGoal) {
  const Vector curve =
      run_sample("cfg/pinball/sarsa_regulator.yaml", GetParam(), {{"experiment/trials", "550"}});
  ASSERT_EQ(curve.size(), 50);
  EXPECT_TRUE(curve.allFinite());
  EXPECT_LE(curve.maxCoeff(), 0);
  EXPECT_GE(curve.minCoeff(), -3.01 * 400);
  EXPECT_GT(mean_tail(curve, 10), -500);
  EXPECT_GT(mean_tail(curve, 10), curve.head(10).mean() + 100);
  EXPECT_GT(curve.maxCoeff(), -300);
}

INSTANTIATE_TEST_SUITE_P(Seeds, LearningPinballRegulator, ::testing::Values(1, 2, 3));

// cfg/cart_double_pole/sarsa_swingup.yaml: the swing-up is not learned within the test budget
// (after 2,000 episodes every greedy test still ends at the end stop, -10000: the best test
// return of seeds 1-3 is -10239), so the test checks a weaker property that still needs
// learning: the value of the greedy action at the test start, initialised in [0, 1], has moved
// well down towards the discounted return (gamma 0.97) of the greedy test episode from there,
// without passing it. Seed 1: after 1,000 episodes value -156, return -2422 (under 1 s in the
// release build: most episodes end at the end stop within 60 steps).
TEST(LearningCartDoublePole, SwingupSarsaPredictsTheReturnOfTheStartState) {
  const auto [value, ret] =
      start_value_and_return("cfg/cart_double_pole/sarsa_swingup.yaml", 1, 1100, 0.97);
  ASSERT_TRUE(std::isfinite(value) && std::isfinite(ret));
  // Both poles hang down at the start: at least pi^2 + pi^2 of cost in the first step.
  EXPECT_LT(ret, -2 * M_PI * M_PI);
  EXPECT_LT(value, -80);
  EXPECT_GT(value, ret);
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
