// Windy gridworld and pinball (environment facts, sections 7 and 8).
#include <cmath>

#include "environments/env_test_util.h"

namespace grl::testing {
namespace {

std::string windy() {
  return "environment:\n  type: environment/modeled\n  model:\n    type: model/windy\n"
         "  task:\n    type: task/windy/movement\n";
}

TEST(Windy, MovesWindAndClipping) {
  auto tree = build(windy());
  auto* model = tree->get<Model>("environment/model");
  Vector next;
  EXPECT_EQ(model->step(constant({3, 3, 0}), constant({2}), &next), 1);  // right from column 3
  EXPECT_TRUE(next.isApprox(constant({4, 4, 0})));                       // wind of column 3 (1)
  model->step(constant({6, 3, 0}), constant({3.7}), &next);              // 3.7 acts as 3 (left)
  EXPECT_TRUE(next.isApprox(constant({5, 5, 0})));                       // wind of column 6 (2)
  model->step(constant({7, 6, 0}), constant({0}), &next);                // up, clipped at the top
  EXPECT_TRUE(next.isApprox(constant({7, 6, 0})));
  model->step(constant({0, 0, 0}), constant({1}), &next);  // down and left clipped
  EXPECT_TRUE(next.isApprox(constant({0, 0, 0})));
  model->step(constant({9, 2, 0}), constant({2}), &next);
  EXPECT_TRUE(next.isApprox(constant({9, 2, 0})));
}

TEST(Windy, ShortestPathTakes15StepsWithReward15Negative) {
  auto tree = build(windy());
  auto* env = tree->get<Environment>("environment");
  // An optimal route (Sutton & Barto): 9 right, 4 down, 2 left.
  const int plan[] = {2, 2, 2, 2, 2, 2, 2, 2, 2, 1, 1, 1, 1, 3, 3};
  int k = 0;
  EpisodeResult r = run_episode(
      env, 0, [&](const Observation&) { return constant({double(plan[k++])}); }, 15);
  EXPECT_EQ(r.steps, 15);
  EXPECT_EQ(r.terminal, kAbsorbing);
  EXPECT_EQ(r.reward, -15);
  EXPECT_TRUE(r.last.v.isApprox(constant({7, 3})));
  Observation obs;
  env->start(1, &obs);
  EXPECT_TRUE(obs.v.isApprox(constant({0, 3})));
  EXPECT_EQ(provided(*tree, "environment/task/action_max")[0], 3);
  EXPECT_TRUE(provided(*tree, "environment/task/observation_max").isApprox(constant({9, 6})));
}

std::string pinball(const std::string& task = "task/pinball/movement",
                    const std::string& extra = "") {
  return "environment:\n  type: environment/modeled\n  model:\n    type: model/pinball\n" + extra +
         "  task:\n    type: " + task + "\n";
}

TEST(PinballModel, FreeMotionIsExplicitEulerPositionFirst) {
  auto tree = build(pinball());
  auto* model = tree->get<Model>("environment/model");
  Vector next;
  EXPECT_DOUBLE_EQ(model->step(constant({0.1, 0.3, 0.2, 0.1, 0}), constant({1, -1}), &next), 0.05);
  double x = 0.1, y = 0.3, vx = 0.2, vy = 0.1;
  for (int i = 0; i < 5; ++i) {
    x += vx * 0.01;
    y += vy * 0.01;
    vx += 0.01;
    vy -= 0.01;
  }
  EXPECT_NEAR(next[0], x, 1e-15);
  EXPECT_NEAR(next[1], y, 1e-15);
  EXPECT_NEAR(next[2], vx, 1e-15);
  EXPECT_NEAR(next[3], vy, 1e-15);
  EXPECT_NEAR(next[4], 0.05, 1e-15);
}

TEST(PinballModel, BlocksReflectWithRestitution) {
  auto tree = build(pinball());
  auto* model = tree->get<Model>("environment/model");
  // Moving right towards block 1 (x = 0.2): bounces back at half speed and never enters it.
  Vector s = constant({0.15, 0.5, 1.0, 0, 0}), next;
  for (int k = 0; k < 4; ++k) {  // 0.2 s: one bounce, not yet back at the outer wall
    model->step(s, constant({0, 0}), &next);
    s = next;
    EXPECT_LE(s[0], 0.2 + 1e-12);
  }
  EXPECT_NEAR(s[2], -0.5, 1e-12);
  EXPECT_NEAR(s[3], 0, 1e-12);
  // Falling onto the floor (outer wall): the vertical velocity reverses.
  s = constant({0.1, 0.02, 0.1, -0.6, 0});
  for (int k = 0; k < 4; ++k) {
    model->step(s, constant({0, 0}), &next);
    s = next;
  }
  EXPECT_NEAR(s[3], 0.3, 1e-12);
  EXPECT_NEAR(s[2], 0.05, 1e-12);
}

TEST(PinballMovement, StartGoalAndTimeout) {
  auto tree = build(pinball());
  auto* task = tree->get<Task>("environment/task");
  Vector s;
  task->start(0, &s);
  EXPECT_TRUE(s.isApprox(constant({0.1, 0.1, 0, 0, 0})));
  Observation obs;
  int terminal;
  task->observe(constant({0.9 + 0.049, 0.9 - 0.049, 0, 0, 1}), &obs, &terminal);
  EXPECT_EQ(terminal, kAbsorbing);
  task->observe(constant({0.9 + 0.051, 0.9, 0, 0, 1}), &obs, &terminal);
  EXPECT_EQ(terminal, kContinue);
  task->observe(constant({0.5, 0.5, 0, 0, 10.001}), &obs, &terminal);
  EXPECT_EQ(terminal, kTimeout);
  double r;
  task->evaluate(s, constant({0, 0}), constant({0.9, 0.9, 0, 0, 1}), &r);
  EXPECT_EQ(r, 100);
  task->evaluate(s, constant({0, 0}), constant({0.5, 0.9, 0, 0, 1}), &r);
  EXPECT_EQ(r, -1);
  EpisodeResult e = run_episode(tree->get<Environment>("environment"), 1, [](const Observation&) {
    return constant({0, 0});
  });
  // Time is accumulated by adding 0.05 per step: after 200 steps it is 10.000000000000007 > 10.
  EXPECT_EQ(e.steps, 200);
}

TEST(PinballRegulator, Defaults) {
  auto tree = build(pinball("task/pinball/regulator"));
  const Configuration& c = tree->get<Task>("environment/task")->configuration();
  EXPECT_TRUE(c.get<Vector>("q").isApprox(constant({5, 1, 0, 0})));
  EXPECT_TRUE(c.get<Vector>("stddev").isApprox(constant({0.01, 0.01, 0, 0})));
  EXPECT_DOUBLE_EQ(c.get<double>("timeout"), 20);
}

}  // namespace
}  // namespace grl::testing
