// Cart-double-pole: dynamics against the facts' Lagrangian, energy, symmetry and the tasks
// (environment facts, section 3).
#include <Eigen/Dense>
#include <cmath>

#include "environments/env_test_util.h"

namespace grl::testing {
namespace {

struct H {
  double h1, h2, h3, h4, h5, h6, h7, h8;
};
H constants() {
  const double m = 0.5, m1 = 0.5, m2 = 0.5, l1 = 0.3, l2 = 0.3, L1 = 0.6, L2 = 0.6, g = 9.82;
  const double J1 = m1 * L1 * L1 / 3, J2 = m2 * L2 * L2 / 3;
  return {m + m1 + m2,
          m1 * l1 + m2 * L1,
          m2 * l2,
          m1 * l1 * l1 + m2 * L1 * L1 + J1,
          m2 * l2 * L1,
          m2 * l2 * l2 + J2,
          (m1 * l1 + m2 * L1) * g,
          m2 * l2 * g};
}

Eigen::Matrix3d mass(const H& h, const Vector& s) {
  Eigen::Matrix3d M;
  M << h.h1, h.h2 * std::cos(s[1]), h.h3 * std::cos(s[2]), h.h2 * std::cos(s[1]), h.h4,
      h.h5 * std::cos(s[1] - s[2]), h.h3 * std::cos(s[2]), h.h5 * std::cos(s[1] - s[2]), h.h6;
  return M;
}

double energy(const Vector& s) {
  const H h = constants();
  const Eigen::Vector3d qd(s[3], s[4], s[5]);
  return 0.5 * qd.dot(mass(h, s) * qd) + h.h7 * std::cos(s[1]) + h.h8 * std::cos(s[2]);
}

std::string yaml(const std::string& task = "task/cart_double_pole/balancing") {
  return modeled(dynamical("dynamics/cart_double_pole"), "    type: " + task + "\n");
}

TEST(CartDoublePoleDynamics, DerivativeMatchesLagrangianAtAChosenState) {
  auto tree = build(yaml());
  const auto* dyn = tree->get<Dynamics>("environment/model/dynamics");
  const Vector s = constant({0.2, 0.3, -0.4, 0.5, -1.0, 2.0, 0});
  const double f = 3;
  const Vector xd = derivative(*dyn, s, constant({f}));
  const H h = constants();
  const double t1 = s[1], t2 = s[2], w1 = s[4], w2 = s[5];
  Eigen::Matrix3d C;
  C << 0, -h.h2 * w1 * std::sin(t1), -h.h3 * w2 * std::sin(t2), 0, 0, h.h5 * w2 * std::sin(t1 - t2),
      0, -h.h5 * w1 * std::sin(t1 - t2), 0;
  const Eigen::Vector3d G(0, -h.h7 * std::sin(t1), -h.h8 * std::sin(t2)), U(f, 0, 0),
      qd(s[3], w1, w2);
  const Eigen::Vector3d acc = mass(h, s).inverse() * (U - C * qd - G);
  EXPECT_NEAR(xd[0], 0.5, 1e-15);
  EXPECT_NEAR(xd[1], -1.0, 1e-15);
  EXPECT_NEAR(xd[2], 2.0, 1e-15);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(xd[3 + i], acc[i], 1e-10) << i;
  EXPECT_EQ(xd[6], 1);
}

TEST(CartDoublePoleDynamics, EnergyIsConservedWithoutForce) {
  auto tree = build(yaml());
  auto* model = tree->get<Model>("environment/model");
  Vector s = constant({0, 0.5, -0.3, 0, 0, 0, 0}), next;
  const double e0 = energy(s);
  for (int k = 0; k < 200; ++k) {
    model->step(s, constant({0}), &next);
    s = next;
    ASSERT_LT(std::fabs(s[0]), 2.4);
  }
  EXPECT_NEAR(energy(s), e0, 1e-4 * std::fabs(e0));
}

TEST(CartDoublePoleDynamics, MirroredStateAndForceGiveMirroredTrajectories) {
  auto tree = build(yaml());
  auto* model = tree->get<Model>("environment/model");
  Vector a = constant({0.1, 0.05, -0.02, 0.2, 0.3, -0.1, 0}), b = a, na, nb;
  b.head(6) = -b.head(6);
  for (int k = 0; k < 60; ++k) {
    const double f = 5 * std::sin(0.5 * k);
    model->step(a, constant({f}), &na);
    model->step(b, constant({-f}), &nb);
    a = na;
    b = nb;
  }
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(a[i], -b[i], 1e-9) << i;
}

TEST(CartDoublePoleBalancing, StartFailureReward) {
  auto tree = build(yaml(), 5);
  auto* task = tree->get<Task>("environment/task");
  Vector s;
  for (int test : {0, 1}) {
    for (int k = 0; k < 50; ++k) {
      task->start(test, &s);
      EXPECT_EQ(s.size(), 7);
      EXPECT_LE(std::fabs(s[1]), 0.005);
      EXPECT_EQ(s[2], 0);
    }
  }
  Observation obs;
  int terminal;
  task->observe(constant({0, 0.7, -0.7, 0, 0, 0, 0}), &obs, &terminal);
  EXPECT_EQ(terminal, kContinue);
  task->observe(constant({0, 0, 0.7000001, 0, 0, 0, 0}), &obs, &terminal);
  EXPECT_EQ(terminal, kAbsorbing);
  task->observe(constant({0, 0, 0, 0, 0, 0, 9.991}), &obs, &terminal);
  EXPECT_EQ(terminal, kTimeout);
  double r;
  task->evaluate(constant({1, 0.1, -0.2, 0, 0, 0, 0}), constant({0}), Vector::Zero(7), &r);
  EXPECT_NEAR(r, 6.2 - 1.3, 1e-12);
  task->evaluate(Vector::Zero(7), constant({0}), constant({2.5, 0, 0, 0, 0, 0, 0}), &r);
  EXPECT_EQ(r, 0);
  EXPECT_EQ(provided(*tree, "environment/task/reward_max")[0], 6.2);
}

TEST(CartDoublePole, TimeoutOf4Point99GivesHundredSteps) {
  // The regulator never fails, so the episode length is set by the integrated time alone.
  auto tree = build(modeled(dynamical("dynamics/cart_double_pole"),
                            "    type: task/cart_double_pole/regulator\n    timeout: 4.99\n"),
                    1);
  EpisodeResult r = run_episode(tree->get<Environment>("environment"), 1,
                                [](const Observation&) { return constant({0}); });
  EXPECT_EQ(r.steps, 100);
  EXPECT_EQ(r.terminal, kTimeout);
}

TEST(CartDoublePoleSwingup, IntendedObservationStartAndReward) {
  auto tree = build(yaml("task/cart_double_pole/swingup"), 2);
  auto* task = tree->get<Task>("environment/task");
  Vector s;
  task->start(1, &s);
  EXPECT_EQ(s.size(), 7);
  EXPECT_LE(std::fabs(s[1] - M_PI), 0.05);
  EXPECT_DOUBLE_EQ(s[2], M_PI);
  Observation obs;
  int terminal;
  task->observe(s, &obs, &terminal);
  EXPECT_EQ(obs.v.size(), 6);
  EXPECT_NEAR(obs.v[2], 0, 1e-12);  // hanging down observed as 0
  EXPECT_EQ(terminal, kContinue);
  task->observe(constant({0, 0, 0, 0, 0, 0, 0}), &obs, &terminal);
  EXPECT_NEAR(obs.v[1], M_PI, 1e-12);
  EXPECT_NEAR(obs.v[2], M_PI, 1e-12);
  double r;
  task->evaluate(constant({1, 0.5, -0.5, 1, 1, 1, 0}), constant({0}), Vector::Zero(7), &r);
  EXPECT_NEAR(r, -2 - 0.1 - 0.25 - 0.1 - 0.25 - 0.1, 1e-12);
  task->observe(constant({2.41, 0, 0, 0, 0, 0, 0}), &obs, &terminal);
  EXPECT_EQ(terminal, kAbsorbing);
  task->observe(constant({0, 0, 0, 0, 0, 0, 9.9901}), &obs, &terminal);
  EXPECT_EQ(terminal, kTimeout);
}

TEST(CartDoublePoleRegulator, DefaultsAndBounds) {
  auto tree = build(yaml("task/cart_double_pole/regulator"));
  const Configuration& c = tree->get<Task>("environment/task")->configuration();
  EXPECT_TRUE(c.get<Vector>("stddev").isApprox(constant({0.01, 0.01, 0.01, 0, 0, 0})));
  EXPECT_TRUE(c.get<Vector>("q").isApprox(constant({1, 1, 1, 0, 0, 0})));
  EXPECT_DOUBLE_EQ(c.get<double>("timeout"), 9.99);
  EXPECT_TRUE(provided(*tree, "environment/task/observation_max")
                  .isApprox(constant({2.4, M_PI, M_PI, 10, 5 * M_PI, 5 * M_PI})));
  EXPECT_EQ(provided(*tree, "environment/task/action_max")[0], 20);
}

}  // namespace
}  // namespace grl::testing
