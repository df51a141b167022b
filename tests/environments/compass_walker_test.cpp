// Compass walker (environment facts, section 9): integration, heel strikes, the passive gait,
// the tasks' rules and the sandbox variant.
#include <cmath>

#include "environments/env_test_util.h"
#include "grl/signals/signal.h"

namespace grl::testing {
namespace {

std::string walker(const std::string& task = "task/compass_walker/walk",
                   const std::string& extra = "") {
  return "environment:\n  type: environment/modeled\n  model:\n    type: model/compass_walker\n"
         "  task:\n    type: " +
         task + "\n" + extra;
}

// theta'' = sin(theta - g); phi'' = sin(phi) (theta'^2 - cos(theta - g)) + theta'' + u, on
// (theta, phi, thetad, phid).
std::vector<double> walker_deriv(const std::vector<double>& s, double u, double g = 0.004) {
  const double tdd = std::sin(s[0] - g);
  return {s[2], s[3], tdd, std::sin(s[1]) * (s[2] * s[2] - std::cos(s[0] - g)) + tdd + u};
}

TEST(CompassWalkerModel, ControlStepIsTwentyRk4StepsWithoutAStrike) {
  auto tree = build(walker());
  auto* model = tree->get<Model>("environment/model");
  Vector s;
  tree->get<Task>("environment/task")->start(1, &s);
  Vector next;
  EXPECT_NEAR(model->step(s, constant({0.3}), &next), 0.2, 1e-15);
  std::vector<double> x = {s[0], s[1], s[2], s[3]};
  for (int i = 0; i < 20; ++i)
    x = rk4_step([](const std::vector<double>& v) { return walker_deriv(v, 0.3); }, x, 0.01);
  EXPECT_NEAR(next[0], x[0], 1e-13);
  EXPECT_NEAR(next[1], x[1], 1e-13);
  EXPECT_NEAR(next[2], x[2], 1e-13);
  EXPECT_NEAR(next[3], x[3], 1e-13);
  EXPECT_EQ(next[4], 0);                                      // no heel strike
  EXPECT_NEAR(next[7], -next[2] * std::cos(next[0]), 1e-15);  // hip velocity
  EXPECT_NEAR(next[6], -std::sin(s[0]), 1e-15);               // hip x at the start of the step
  EXPECT_DOUBLE_EQ(next[9], 0.2);
}

TEST(CompassWalkerWalk, PassiveGaitWalksThe1001StepTestEpisode) {
  auto tree = build(walker());
  auto* env = tree->get<Environment>("environment");
  auto* model = tree->get<Model>("environment/model");
  auto* task = tree->get<Task>("environment/task");
  Vector s, next;
  task->start(1, &s);
  EXPECT_DOUBLE_EQ(s[10], 200);  // test episodes run for twice the timeout
  int strikes = 0, steps = 0, terminal = kContinue;
  std::vector<double> distances;
  double reward_sum = 0;
  Observation obs;
  while (terminal == kContinue) {
    model->step(s, constant({0}), &next);
    task->observe(next, &obs, &terminal);
    double r;
    task->evaluate(s, constant({0}), next, &r);
    reward_sum += r;
    ++steps;
    if (next[4] != 0) {
      ++strikes;
      distances.push_back(next[8]);
      EXPECT_NEAR(r, std::min(200 * std::sin(next[0]), 30.0), 1e-12);
      EXPECT_GT(next[0], 0);  // the new stance leg starts behind the hip
    } else {
      EXPECT_EQ(r, -1);
    }
    s = next;
  }
  EXPECT_EQ(terminal, kTimeout);
  EXPECT_EQ(steps, 1001);
  EXPECT_GT(strikes, 40);
  // The nominal start is on the period-one gait: every step has the same length, 2 sin(0.153).
  for (size_t k = 1; k < distances.size(); ++k)
    EXPECT_NEAR(distances[k], 2 * std::sin(0.1534), 2e-3);
  EpisodeResult e = run_episode(env, 1, [](const Observation&) { return constant({0}); });
  EXPECT_EQ(e.steps, 1001);
  EXPECT_NEAR(e.reward, reward_sum, 1e-9);
}

TEST(CompassWalkerWalk, StartObservationBoundsAndFalls) {
  auto tree = build(walker(), 11);
  auto* task = tree->get<Task>("environment/task");
  Vector s;
  for (int k = 0; k < 200; ++k) {
    task->start(0, &s);
    EXPECT_NEAR(s[0], 0.1534, 0.2 * 0.1534 + 1e-12);
    EXPECT_NEAR(s[2], -0.1561, 0.2 * 0.1561 + 1e-12);
    EXPECT_GE(s[2] * s[2] / 2 + std::cos(s[0]) * std::cos(0.004), std::cos(0.004));
    EXPECT_DOUBLE_EQ(s[10], 100);
  }
  task->start(1, &s);
  EXPECT_DOUBLE_EQ(s[0], 0.1534);
  EXPECT_DOUBLE_EQ(s[3], -0.0073);
  Observation obs;
  int terminal;
  task->observe(s, &obs, &terminal);
  ASSERT_EQ(obs.v.size(), 5);  // observe [1,1,1,1,1,0,0]
  EXPECT_NEAR(obs.v[1], 0.3068 - 2 * 0.1534, 1e-15);
  EXPECT_NEAR(obs.v[3], -0.0073 + 2 * 0.1561, 1e-15);
  EXPECT_EQ(provided(*tree, "environment/task/observation_dims")[0], 5);
  EXPECT_TRUE(provided(*tree, "environment/task/observation_max")
                  .isApprox(constant({M_PI / 8, M_PI / 4, M_PI, M_PI, 0.5})));
  EXPECT_EQ(provided(*tree, "environment/task/action_max")[0], 1.2);
  Vector fall = s;
  fall[0] = M_PI / 8 + 1e-9;
  fall[1] = 2 * fall[0];
  task->observe(fall, &obs, &terminal);
  EXPECT_EQ(terminal, kAbsorbing);
  double r;
  task->evaluate(s, constant({0}), fall, &r);
  EXPECT_EQ(r, -100);
  fall[0] = 0;
  fall[1] = M_PI / 4 + 1e-9;
  task->observe(fall, &obs, &terminal);
  EXPECT_EQ(terminal, kAbsorbing);
}

TEST(CompassWalkerWalk, StepsOptionEndsAtTheFirstHeelStrike) {
  auto tree = build(walker("task/compass_walker/walk", "    steps: 1\n"));
  EpisodeResult r = run_episode(tree->get<Environment>("environment"), 1,
                                [](const Observation&) { return constant({0}); });
  EXPECT_EQ(r.terminal, kTimeout);
  EXPECT_LT(r.steps, 40);
  EXPECT_GT(r.reward, -40);  // ended with the strike bonus
}

TEST(CompassWalkerVref, VelocityTrackingRewardAndControlCost) {
  auto tree = build(
      walker("task/compass_walker/vref") +
      "other:\n  type: environment/modeled\n"
      "  model:\n    type: model/compass_walker\n  task:\n    type: task/compass_walker/vrefu\n");
  auto* vref = tree->get<Task>("environment/task");
  auto* vrefu = tree->get<Task>("other/task");
  Vector s;
  vref->start(1, &s);
  Vector next = s;
  next[7] = 0.17;
  double r, ru;
  vref->evaluate(s, constant({5}), next, &r);
  vrefu->evaluate(s, constant({5}), next, &ru);
  EXPECT_NEAR(r, 0.1 * (4 - 100 * 0.05 * 0.05), 1e-12);
  EXPECT_NEAR(ru, r - 0.001 * 25, 1e-12);
  next[7] = 0.5;
  vref->evaluate(s, constant({0}), next, &r);
  EXPECT_EQ(r, 0);
  EXPECT_EQ(provided(*tree, "environment/task/action_max")[0], 10);
}

TEST(CompassWalkerSandbox, MatchesTheModeledWalkerAndAveragesVelocity) {
  const std::string sandbox =
      "sandbox:\n  type: environment/sandbox\n  model:\n    type: sandbox_model/compass_walker\n"
      "  task:\n    type: task/compass_walker/walk\n"
      "average:\n  type: environment/sandbox\n  model:\n    type: sandbox_model/compass_walker\n"
      "    use_avg_velocity: 1\n  task:\n    type: task/compass_walker/walk\n    observe: [1, 1, "
      "1, 1, 1, 1, 0]\n";
  auto tree = build(walker() + sandbox);
  auto* modeled_env = tree->get<Environment>("environment");
  auto* sandbox_env = tree->get<Environment>("sandbox");
  auto* average_env = tree->get<Environment>("average");
  Observation a, b, c;
  modeled_env->start(1, &a);
  sandbox_env->start(1, &b);
  average_env->start(1, &c);
  Vector sa, sb;
  for (int k = 0; k < 60; ++k) {
    const Vector u = constant({0.2 * std::sin(0.1 * k)});
    double ra, rb, rc;
    int ta, tb, tc;
    modeled_env->step(u, &a, &ra, &ta);
    sandbox_env->step(u, &b, &rb, &tb);
    average_env->step(u, &c, &rc, &tc);
    ASSERT_TRUE(a.v.isApprox(b.v, 1e-14));
    ASSERT_EQ(ra, rb);
    ASSERT_EQ(ta, tb);
  }
  sb = tree->get<VectorSignal>("average/state")->get();
  EXPECT_NEAR(sb[7], (sb[5] - std::sin(sb[0]) - sb[6]) / 0.2, 1e-12);
  EXPECT_NEAR(c.v[5], sb[7], 1e-15);
}

}  // namespace
}  // namespace grl::testing
