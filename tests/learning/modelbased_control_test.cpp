// Model-based control samples for tasks whose SARSA samples do not learn within a test budget:
// iLQG with the true model (observation_model/fixed) on the swimmer reaching task and the
// cart-double-pole swing-up. Each test runs one test episode of the sample with a fixed seed and
// compares it with the same episode under zero action.
#include "grl/environments/regulator.h"
#include "learning/env_sample_util.h"

namespace grl::testing {
namespace {

struct EpisodeResult {
  Vector last;  // last observation
  double ret = 0;
  int steps = 0;
  int terminal = 0;
};

// One test episode of the sample's test agent, or (zero = true) of zero actions (`actions`
// elements) in the same environment.
EpisodeResult run_episode(const std::string& cfg, uint64_t seed, bool zero, int actions) {
  auto tree = load_sample(cfg, seed);
  tree->instantiate();
  auto* env = tree->get<Environment>("experiment/environment");
  auto* agent = tree->get<Agent>("experiment/test_agent");
  EpisodeResult res;
  EXPECT_TRUE(env && agent);
  if (!env || !agent) return res;
  Observation obs;
  Action action;
  env->start(1, &obs);
  if (zero)
    action.v = Vector::Zero(actions);
  else
    agent->start(obs, &action);
  while (res.terminal == 0) {
    double r = 0;
    const double tau = env->step(action.v, &obs, &r, &res.terminal);
    res.ret += r;
    ++res.steps;
    if (res.terminal == 0 && !zero) agent->step(tau, obs, r, &action);
  }
  res.last = obs.v;
  return res;
}

// cfg/swimmer/ilqg.yaml: one 10 s test episode (101 steps of 0.1 s) from 15 m. Seed 1: the nose
// ends 11.68 m from the target (return -1329.9); with zero torque it stays 13.50 m away (the nose
// is 1.5 m ahead of the centre of mass; return -1511.6). About 13 s in the release build.
TEST(SwimmerIlqg, SwimsTheNoseTowardsTheTarget) {
  const EpisodeResult ctrl = run_episode("cfg/swimmer/ilqg.yaml", 1, false, 2);
  const EpisodeResult idle = run_episode("cfg/swimmer/ilqg.yaml", 1, true, 2);
  ASSERT_EQ(ctrl.last.size(), 9);
  ASSERT_EQ(idle.last.size(), 9);
  EXPECT_EQ(ctrl.steps, 101);
  EXPECT_EQ(ctrl.terminal, 1);
  const double dc = ctrl.last.head(2).norm(), di = idle.last.head(2).norm();
  EXPECT_NEAR(di, 13.5, 1e-9);  // at rest, straight, centre of mass 15 m away
  EXPECT_LT(dc, 12.5) << "idle: " << di;
  EXPECT_GT(ctrl.ret, idle.ret + 100);
}

// cfg/cart_double_pole/swingup_ilqg.yaml: one 200-step test episode from both poles hanging.
// Seed 1: both poles end upright within 0.04 rad (the second after a full turn) with angular rates
// below 0.06 rad/s, the cart 0.06 m from the centre, return -1906.6; with zero force the poles
// keep hanging (return -3902.3). About 18 s in the release build. The result depends on the
// random start angle of pole 1: from seed 2 the optimised trajectory hits the end stop.
TEST(CartDoublePoleIlqg, SwingsBothPolesUpAndBalancesThem) {
  const EpisodeResult ctrl = run_episode("cfg/cart_double_pole/swingup_ilqg.yaml", 1, false, 1);
  const EpisodeResult idle = run_episode("cfg/cart_double_pole/swingup_ilqg.yaml", 1, true, 1);
  ASSERT_EQ(ctrl.last.size(), 6);
  EXPECT_EQ(ctrl.terminal, 1);  // timeout, not the end stop
  EXPECT_EQ(ctrl.steps, 200);
  // The observation holds theta + pi (unwrapped): upright at odd multiples of pi.
  const double a1 = upright_distance(ctrl.last[1] - M_PI), a2 = upright_distance(ctrl.last[2] - M_PI);
  EXPECT_LT(std::fabs(a1), 0.1) << ctrl.last.transpose();
  EXPECT_LT(std::fabs(a2), 0.1) << ctrl.last.transpose();
  EXPECT_LT(std::fabs(ctrl.last[4]), 0.5);
  EXPECT_LT(std::fabs(ctrl.last[5]), 0.5);
  EXPECT_LT(std::fabs(ctrl.last[0]), 0.5);
  // Hanging costs about 2 pi^2 per step.
  EXPECT_LT(idle.ret, -3500);
  EXPECT_GT(ctrl.ret, idle.ret + 1000);
}

}  // namespace
}  // namespace grl::testing
