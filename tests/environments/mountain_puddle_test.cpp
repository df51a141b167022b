// Mountain world and puddle world (environment facts, sections 5 and 6).
#include <cmath>

#include "environments/env_test_util.h"
#include "grl/environments/puddle_map.h"

namespace grl::testing {
namespace {

const char* kMap = "map:\n  type: mapping/puddle\n  seed: 3\n  smoothing: 0.08\n  steepness: 2\n";

std::string mountain(const std::string& dyn_extra = "") {
  return std::string(kMap) +
         "environment:\n  type: environment/modeled\n  model:\n    type: model/dynamical\n"
         "    control_step: 0.05\n    integration_steps: 5\n    dynamics:\n"
         "      type: dynamics/mountain\n      map: map\n" +
         dyn_extra + "  task:\n    type: task/mountain/regulator\n";
}

std::string puddle(const std::string& extra = "") {
  return std::string(kMap) +
         "environment:\n  type: environment/modeled\n  model:\n    type: model/puddle\n    map: "
         "map\n" +
         extra + "  task:\n    type: task/puddle/regulator\n    map: map\n";
}

TEST(MountainDynamics, DerivativeFollowsTheSlopeOfTheMap) {
  auto tree = build(mountain("      mass: 2\n      gravity: 1\n      friction: 0.5\n"));
  const auto* map = tree->get<PuddleMap>("map");
  const auto* dyn = tree->get<Dynamics>("environment/model/dynamics");
  const double x = 0.37, y = 0.61, xd = 0.4, yd = -0.3, ux = 0.8, uy = -0.5;
  const Vector d = derivative(*dyn, constant({x, y, xd, yd, 0}), constant({ux, uy}));
  const double ax = std::atan((map->height(x + 0.01, y) - map->height(x - 0.01, y)) / 0.02);
  const double ay = std::atan((map->height(x, y + 0.01) - map->height(x, y - 0.01)) / 0.02);
  EXPECT_NEAR(d[0], xd, 1e-15);
  EXPECT_NEAR(d[1], yd, 1e-15);
  EXPECT_NEAR(d[2], (ux / 2 - (0.5 * xd + std::sin(ax))) * std::cos(ax), 1e-12);
  EXPECT_NEAR(d[3], (uy / 2 - (0.5 * yd + std::sin(ay))) * std::cos(ay), 1e-12);
  EXPECT_EQ(d[4], 1);
}

TEST(MountainDynamics, WallsAreStiffSprings) {
  auto tree = build(mountain("      friction: 0\n      stiffness: 1000\n"));
  const auto* dyn = tree->get<Dynamics>("environment/model/dynamics");
  const Vector in = derivative(*dyn, constant({0.5, 0.5, 0, 0, 0}), constant({0, 0}));
  const Vector out = derivative(*dyn, constant({-0.02, 1.03, 0, 0, 0}), constant({0, 0}));
  const Vector edge = derivative(*dyn, constant({0, 1, 0, 0, 0}), constant({0, 0}));
  EXPECT_NEAR(out[2] - edge[2], 20, 0.5);  // + k * 0.02, up to the slope change
  EXPECT_NEAR(out[3] - edge[3], -30, 0.5);
  EXPECT_LT(std::fabs(in[2]), 5);
}

TEST(MountainRegulator, EpisodeHas400StepsAndDefaults) {
  auto tree = build(mountain());
  EpisodeResult r = run_episode(tree->get<Environment>("environment"), 1, [](const Observation&) {
    return constant({0.3, -0.2});
  });
  EXPECT_EQ(r.steps, 400);
  EXPECT_EQ(r.terminal, kTimeout);
  const Configuration& c = tree->get<Task>("environment/task")->configuration();
  EXPECT_TRUE(c.get<Vector>("goal").isApprox(constant({0.9, 0.9, 0, 0})));
  EXPECT_TRUE(c.get<Vector>("r").isApprox(constant({0.01, 0.01})));
  EXPECT_TRUE(
      provided(*tree, "environment/task/observation_min").isApprox(constant({0, 0, -2, -2})));
  Vector s;
  tree->get<Task>("environment/task")->start(1, &s);
  EXPECT_TRUE(s.isApprox(constant({0.1, 0.1, 0, 0, 0})));
}

TEST(MountainRegulator, TimeoutOfTenSecondsGives201Steps) {
  std::string y = mountain();
  y += "    timeout: 10\n";
  auto tree = build(y);
  EpisodeResult r = run_episode(tree->get<Environment>("environment"), 1, [](const Observation&) {
    return constant({0, 0});
  });
  EXPECT_EQ(r.steps, 201);
}

TEST(PuddleModel, EulerSubStepsWithDepthReadOnceAndBounces) {
  auto tree = build(puddle("    drag: 0.3\n"));
  const auto* map = tree->get<PuddleMap>("map");
  auto* model = tree->get<Model>("environment/model");
  const Vector s = constant({0.4, 0.7, 0.5, -0.2, 1.0});
  Vector next;
  EXPECT_DOUBLE_EQ(model->step(s, constant({1, -0.5}), &next), 0.05);
  const double rho = std::pow(0.3 + 0.7 * map->height(0.4, 0.7), 0.2);
  double x = 0.4, y = 0.7, vx = 0.5, vy = -0.2, t = 1.0;
  for (int i = 0; i < 5; ++i) {
    x += 0.01 * vx;
    y += 0.01 * vy;
    vx = (vx + 0.01 * 1) * rho;
    vy = (vy + 0.01 * -0.5) * rho;
    t += 0.01;
  }
  EXPECT_NEAR(next[0], x, 1e-15);
  EXPECT_NEAR(next[1], y, 1e-15);
  EXPECT_NEAR(next[2], vx, 1e-15);
  EXPECT_NEAR(next[3], vy, 1e-15);
  EXPECT_NEAR(next[4], t, 1e-15);
}

TEST(PuddleModel, NoDragKeepsVelocity) {
  auto tree = build(puddle());  // drag 1: no damping anywhere
  auto* model = tree->get<Model>("environment/model");
  Vector next;
  model->step(constant({0.3, 0.3, 0.2, 0.1, 0}), constant({0, 0}), &next);
  EXPECT_NEAR(next[2], 0.2, 1e-15);
  EXPECT_NEAR(next[3], 0.1, 1e-15);
  // Bounce: once outside and moving out, the velocity reverses at half speed (then stays).
  model->step(constant({0.999, 0.5, 1.0, 0, 0}), constant({0, 0}), &next);
  EXPECT_NEAR(next[2], -0.5, 1e-15);
  EXPECT_NEAR(next[0], 0.999 + 0.01 - 4 * 0.005, 1e-12);
  model->step(constant({0.5, 0.001, 0, -0.2, 0}), constant({0, 0}), &next);
  EXPECT_NEAR(next[3], 0.1, 1e-15);
}

TEST(PuddleRegulator, PenaltyOnThePreviousStateAnd400Steps) {
  auto tree = build(puddle() + "    penalty: 2\n");
  const auto* map = tree->get<PuddleMap>("map");
  auto* task = tree->get<Task>("environment/task");
  double r;
  const Vector s = constant({0.3, 0.4, 0.1, 0, 0});
  task->evaluate(s, constant({0.5, 0}), constant({0.9, 0.9, 0, 0, 0.05}), &r);
  const double reg = -0.5 * (0.36 + 0.25) - 0.5 * 0.01 * 0.25;
  EXPECT_NEAR(r, reg - 2 * map->height(0.3, 0.4), 1e-12);
  EpisodeResult e = run_episode(tree->get<Environment>("environment"), 1, [](const Observation&) {
    return constant({0.1, 0.1});
  });
  EXPECT_EQ(e.steps, 400);
}

}  // namespace
}  // namespace grl::testing
