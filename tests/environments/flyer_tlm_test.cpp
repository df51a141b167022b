// Flyer2D and the two-link manipulator (environment facts, sections 10 and 12).
#include <cmath>

#include "environments/env_test_util.h"

namespace grl::testing {
namespace {

std::string flyer(const std::string& task_extra = "", const std::string& dyn_extra = "") {
  return "environment:\n  type: environment/modeled\n  model:\n    type: model/dynamical\n"
         "    control_step: 0.05\n    integration_steps: 5\n    dynamics:\n      type: "
         "dynamics/flyer2d\n" +
         dyn_extra + "  task:\n    type: task/flyer2d/regulator\n" + task_extra;
}

TEST(Flyer2dDynamics, DerivativeMatchesEquationsAtAChosenState) {
  auto tree = build(flyer());
  const auto* dyn = tree->get<Dynamics>("environment/model/dynamics");
  const Vector s = constant({0.1, -0.2, 0.3, 0.4, -0.5, 0.6, 0});
  const Vector d = derivative(*dyn, s, constant({0.1, -0.05}));
  const double m = 0.1, l = 0.1, I = m * 4 * l * l / 12, T = 1 + 0.1 - 0.05;
  EXPECT_NEAR(d[0], 0.4, 1e-15);
  EXPECT_NEAR(d[1], -0.5, 1e-15);
  EXPECT_NEAR(d[2], 0.6, 1e-15);
  EXPECT_NEAR(d[3], -T * std::sin(0.3) / m, 1e-12);
  EXPECT_NEAR(d[4], T * std::cos(0.3) / m - 9.81, 1e-12);
  EXPECT_NEAR(d[5], (-0.05 - 0.1) * l / I, 1e-9);
}

TEST(Flyer2dDynamics, WallsAndObstacleBlockMotion) {
  auto tree = build(flyer("", "      obstacle: 1\n"));
  const auto* dyn = tree->get<Dynamics>("environment/model/dynamics");
  const Vector wall = derivative(*dyn, constant({1.01, 0, -0.5, 1, 0, 0, 0}), constant({0, 0}));
  EXPECT_EQ(wall[0], 0);
  EXPECT_EQ(wall[3], 0);  // tilted left: thrust pushes outward (+x) and is cut
  const Vector under =
      derivative(*dyn, constant({0, -0.25, 0, 0, 0.5, 0, 0}), constant({0.5, 0.5}));
  EXPECT_EQ(under[1], 0);
  EXPECT_EQ(under[4], 0);
  const Vector beside =
      derivative(*dyn, constant({0.2, -0.25, 0, 0, 0.5, 0, 0}), constant({0.5, 0.5}));
  EXPECT_EQ(beside[1], 0.5);
  EXPECT_GT(beside[4], 0);
}

TEST(Flyer2dDynamics, MirroredStateAndSwappedRotorsGiveMirroredTrajectories) {
  auto tree = build(flyer());
  auto* model = tree->get<Model>("environment/model");
  Vector a = constant({0.1, 0.0, 0.05, 0.1, 0.2, -0.3, 0}), b = a, na, nb;
  b[0] = -b[0], b[2] = -b[2], b[3] = -b[3], b[5] = -b[5];
  for (int k = 0; k < 20; ++k) {
    const double u1 = 0.02 * std::sin(k), u2 = 0.03 * std::cos(k);
    model->step(a, constant({u1, u2}), &na);
    model->step(b, constant({u2, u1}), &nb);
    a = na;
    b = nb;
  }
  EXPECT_NEAR(a[0], -b[0], 1e-9);
  EXPECT_NEAR(a[1], b[1], 1e-9);
  EXPECT_NEAR(a[2], -b[2], 1e-9);
  EXPECT_NEAR(a[5], -b[5], 1e-9);
}

TEST(Flyer2dRegulator, SixtyStepsRangesAndReward) {
  auto tree = build(flyer("    action_range: 0.2\n"));
  auto* env = tree->get<Environment>("environment");
  // Hover: u1 + u2 = -0.019 cancels the 0.019 N excess of the 1 N base thrust over m g.
  EpisodeResult r = run_episode(env, 1, [](const Observation&) {
    return constant({-0.0095, -0.0095});
  });
  EXPECT_EQ(r.steps, 60);
  EXPECT_EQ(r.terminal, kTimeout);
  EXPECT_NEAR(provided(*tree, "environment/task/action_max")[0], 0.1, 1e-15);
  auto* task = tree->get<Task>("environment/task");
  Observation obs;
  int terminal;
  task->observe(constant({0, 0, 3 * M_PI / 2, 0, 0, 0, 0}), &obs, &terminal);
  EXPECT_NEAR(obs.v[2], -M_PI / 2, 1e-12);
  task->observe(constant({-1, 0, 0, 0, 0, 0, 0}), &obs, &terminal);
  EXPECT_EQ(terminal, kTimeout);  // leaving the box is a non-absorbing end
  EXPECT_FALSE(obs.absorbing);
  double rew;
  // theta replaced by fmod(theta, pi): 3.5 -> 3.5 - pi.
  task->evaluate(constant({0.1, 0.2, 3.5, 0, 0, 0, 0}), constant({0.1, 0}), Vector::Zero(7), &rew);
  EXPECT_NEAR(rew, -0.5 * (0.01 + 0.04 + std::pow(3.5 - M_PI, 2)) - 0.5 * 0.01 * 0.01, 1e-12);
}

std::string tlm(const std::string& task) {
  return modeled(dynamical("dynamics/tlm"), "    type: " + task + "\n");
}

std::vector<double> tlm_deriv(const std::vector<double>& s, double t1, double t2) {
  const double l = 0.4, m1 = 1.25, m2 = 0.8, I1 = 0.066, I2 = 0.043, c1 = 0.2, c2 = 0.2, b1 = 0.08,
               b2 = 0.02;
  const double p1 = m1 * c1 * c1 + m2 * l * l + I1, p2 = m2 * c2 * c2 + I2, p3 = m2 * l * c2;
  const double a2 = s[1], w1 = s[2], w2 = s[3];
  const double M11 = p1 + p2 + 2 * p3 * std::cos(a2), M12 = p2 + p3 * std::cos(a2), M22 = p2;
  const double C11 = b1 - p3 * w2 * std::sin(a2), C12 = -p3 * (w1 + w2) * std::sin(a2),
               C21 = p3 * w1 * std::sin(a2), C22 = b2;
  const double r1 = t1 - C11 * w1 - C12 * w2, r2 = t2 - C21 * w1 - C22 * w2;
  const double det = M11 * M22 - M12 * M12;
  return {w1, w2, (M22 * r1 - M12 * r2) / det, (-M12 * r1 + M11 * r2) / det, 1};
}

double tlm_energy(const Vector& s) {
  const double p1 = 1.25 * 0.04 + 0.8 * 0.16 + 0.066, p2 = 0.8 * 0.04 + 0.043, p3 = 0.8 * 0.4 * 0.2;
  const double c = std::cos(s[1]), w1 = s[2], w2 = s[3];
  return 0.5 * ((p1 + p2 + 2 * p3 * c) * w1 * w1 + 2 * (p2 + p3 * c) * w1 * w2 + p2 * w2 * w2);
}

TEST(TlmDynamics, DerivativeMatchesEquationsAtAChosenState) {
  auto tree = build(tlm("task/tlm/balancing"));
  const auto* dyn = tree->get<Dynamics>("environment/model/dynamics");
  const Vector s = constant({0.3, 1.1, -2.0, 1.5, 0});
  const Vector d = derivative(*dyn, s, constant({0.7, -0.4}));
  const std::vector<double> want = tlm_deriv(to_std(s), 0.7, -0.4);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(d[i], want[i], 1e-12) << i;
  // Beyond 2 pi rad/s outward acceleration is cut.
  const Vector fast = derivative(*dyn, constant({0, 0, 7, -7, 0}), constant({1.5, -1}));
  EXPECT_LE(fast[2], 0);
  EXPECT_GE(fast[3], 0);
}

// The arm is symmetric under mirroring both joint angles, both rates and both torques.
TEST(TlmDynamics, MirroredStateAndTorquesGiveMirroredTrajectories) {
  auto tree = build(tlm("task/tlm/balancing"));
  auto* model = tree->get<Model>("environment/model");
  Vector a = constant({0.4, -1.2, 1.0, -2.0, 0}), b = a, na, nb;
  b.head(4) = -b.head(4);
  for (int k = 0; k < 100; ++k) {
    const double u1 = 1.5 * std::cos(0.2 * k), u2 = std::sin(0.3 * k);
    model->step(a, constant({u1, u2}), &na);
    model->step(b, constant({-u1, -u2}), &nb);
    a = na;
    b = nb;
  }
  EXPECT_GT(std::fabs(a[1] + 1.2), 0.1);  // it moved
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(a[i], -b[i], 1e-9) << i;
}

TEST(TlmDynamics, EnergyDecreasesByTheDampingWork) {
  // No gravity: without torque the kinetic energy only drops by the viscous work
  // integral of b1 w1^2 + b2 w2^2.
  auto tree = build(tlm("task/tlm/balancing"));
  auto* model = tree->get<Model>("environment/model");
  Vector s = constant({0, 0.5, 3, -2, 0}), next;
  const double e0 = tlm_energy(s);
  double work = 0;
  for (int k = 0; k < 200; ++k) {
    const double p0 = 0.08 * s[2] * s[2] + 0.02 * s[3] * s[3];
    model->step(s, constant({0, 0}), &next);
    const double p1 = 0.08 * next[2] * next[2] + 0.02 * next[3] * next[3];
    // Simpson on the midpoint by a half step of the independent integrator.
    std::vector<double> mid = to_std(s);
    for (int i = 0; i < 5; ++i)
      mid = rk4_step([](const std::vector<double>& x) { return tlm_deriv(x, 0, 0); }, mid, 0.005);
    const double pm = 0.08 * mid[2] * mid[2] + 0.02 * mid[3] * mid[3];
    work += 0.05 / 6 * (p0 + 4 * pm + p1);
    s = next;
  }
  EXPECT_LT(tlm_energy(s), e0);
  EXPECT_NEAR(tlm_energy(s), e0 - work, 1e-4 * e0);
}

TEST(TlmBalancing, SixtyOneStepsStartAndReward) {
  auto tree = build(tlm("task/tlm/balancing"), 9);
  auto* env = tree->get<Environment>("environment");
  EpisodeResult r = run_episode(env, 1, [](const Observation&) { return constant({0, 0}); });
  EXPECT_EQ(r.steps, 61);
  auto* task = tree->get<Task>("environment/task");
  Vector s;
  for (int k = 0; k < 100; ++k) {
    task->start(k % 2, &s);
    EXPECT_GE(s[0], 0);
    EXPECT_LT(s[0], 2 * M_PI);
    EXPECT_GE(s[1], 0);
    EXPECT_LT(s[1], 2 * M_PI);
    EXPECT_EQ(s[2], 0);
  }
  Observation obs;
  int terminal;
  task->observe(constant({0, -0.5, 1, 2, 3}), &obs, &terminal);
  EXPECT_NEAR(obs.v[0], M_PI, 1e-12);  // the target is observed as pi
  EXPECT_NEAR(obs.v[1], M_PI - 0.5, 1e-12);
  EXPECT_EQ(terminal, kContinue);
  double rew;
  task->evaluate(s, constant({0, 0}), constant({2 * M_PI + 0.5, -4, 1, -2, 0}), &rew);
  const double a2 = std::fmod(4.0, 2 * M_PI) - 2 * M_PI;
  EXPECT_NEAR(rew, -0.25 - 0.05 - a2 * a2 - 0.2, 1e-12);
  EXPECT_TRUE(provided(*tree, "environment/task/action_max").isApprox(constant({1.5, 1})));
}

TEST(TlmRegulatorAndReaching, DefaultsAndRules) {
  auto tree = build(tlm("task/tlm/regulator"));
  const Configuration& c = tree->get<Task>("environment/task")->configuration();
  EXPECT_TRUE(c.get<Vector>("q").isApprox(constant({1, 1, 0.05, 0.05})));
  EXPECT_TRUE(c.get<Vector>("stddev").isApprox(constant({M_PI / 2, M_PI / 2, 0, 0})));
  EXPECT_DOUBLE_EQ(c.get<double>("timeout"), 10);
  auto reach = build(tlm("task/tlm/reaching"), 4);
  auto* task = reach->get<Task>("environment/task");
  Vector s;
  task->start(0, &s);
  Observation obs;
  int terminal;
  task->observe(s, &obs, &terminal);
  // Arm straight up (phi1 = pi/2): effector at (0, 0.8); the goal lies within radius 0.8.
  const double gx = obs.v[4], gy = obs.v[5] + 0.8;
  EXPECT_LE(std::hypot(gx, gy), 0.8);
  double r;
  task->evaluate(s, constant({0, 0}), s, &r);
  EXPECT_NEAR(r, -(obs.v[4] * obs.v[4] + obs.v[5] * obs.v[5]), 1e-12);
}

}  // namespace
}  // namespace grl::testing
