// Acrobot: dynamics against the Sutton & Barto equations (with theta1-dot squared), energy,
// symmetry, velocity limits and the tasks' rules (environment facts, section 4).
#include <cmath>

#include "environments/env_test_util.h"

namespace grl::testing {
namespace {

// Independent implementation (l1 = 1, m = 1, lc = 0.5, I = 1, g = 9.8), no velocity limits.
std::vector<double> acrobot(const std::vector<double>& s, double tau) {
  const double m1 = 1, m2 = 1, l1 = 1, lc1 = 0.5, lc2 = 0.5, i1 = 1, i2 = 1, g = 9.8;
  const double t1 = s[0], t2 = s[1], w1 = s[2], w2 = s[3];
  const double d1 =
      m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * std::cos(t2)) + i1 + i2;
  const double d2 = m2 * (lc2 * lc2 + l1 * lc2 * std::cos(t2)) + i2;
  const double phi2 = m2 * lc2 * g * std::sin(t1 + t2);
  const double phi1 = -m2 * l1 * lc2 * w2 * w2 * std::sin(t2) -
                      2 * m2 * l1 * lc2 * w2 * w1 * std::sin(t2) +
                      (m1 * lc1 + m2 * l1) * g * std::sin(t1) + phi2;
  const double a2 = (tau + d2 / d1 * phi1 - m2 * l1 * lc2 * w1 * w1 * std::sin(t2) - phi2) /
                    (m2 * lc2 * lc2 + i2 - d2 * d2 / d1);
  const double a1 = -(d2 * a2 + phi1) / d1;
  return {w1, w2, a1, a2, 1};
}

// Kinetic energy with mass matrix [[d1, d2], [d2, m2 lc2^2 + I2]] plus potential energy with
// theta1 = 0 hanging down.
double energy(const Vector& s) {
  const double t1 = s[0], t2 = s[1], w1 = s[2], w2 = s[3];
  const double d1 = 0.25 + (1 + 0.25 + std::cos(t2)) + 2;
  const double d2 = (0.25 + 0.5 * std::cos(t2)) + 1;
  const double m22 = 0.25 + 1;
  const double kinetic = 0.5 * (d1 * w1 * w1 + 2 * d2 * w1 * w2 + m22 * w2 * w2);
  const double potential = -(0.5 + 1) * 9.8 * std::cos(t1) - 0.5 * 9.8 * std::cos(t1 + t2);
  return kinetic + potential;
}

std::string yaml(const std::string& task = "task/acrobot/balancing") {
  return modeled(dynamical("dynamics/acrobot"), "    type: " + task + "\n");
}

TEST(AcrobotDynamics, DerivativeMatchesEquationsAtAChosenState) {
  auto tree = build(yaml());
  const auto* dyn = tree->get<Dynamics>("environment/model/dynamics");
  const Vector s = constant({0.7, -0.4, 1.5, -2.0, 0});
  const Vector xd = derivative(*dyn, s, constant({0.6}));
  const std::vector<double> want = acrobot(to_std(s), 0.6);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(xd[i], want[i], 1e-12) << i;
  // theta1-dot enters the second joint's Coriolis term squared: changing only theta1-dot's
  // sign leaves that term unchanged but flips the cross term.
  const std::vector<double> flipped = acrobot({0.7, -0.4, -1.5, -2.0, 0}, 0.6);
  EXPECT_NEAR(derivative(*dyn, constant({0.7, -0.4, -1.5, -2.0, 0}), constant({0.6}))[3],
              flipped[3], 1e-12);
}

TEST(AcrobotDynamics, EnergyIsConservedWithoutTorque) {
  auto tree = build(yaml());
  auto* model = tree->get<Model>("environment/model");
  Vector s = constant({0.8, 0.3, 0, 0, 0}), next;
  const double e0 = energy(s);
  for (int k = 0; k < 200; ++k) {
    model->step(s, constant({0}), &next);
    s = next;
    ASSERT_LT(std::fabs(s[2]), 4 * M_PI);  // velocity limits not reached
    ASSERT_LT(std::fabs(s[3]), 9 * M_PI);
  }
  EXPECT_NEAR(s[4], 10, 1e-9);
  EXPECT_NEAR(energy(s), e0, 1e-4);
}

TEST(AcrobotDynamics, MirroredStateAndTorqueGiveMirroredTrajectories) {
  auto tree = build(yaml());
  auto* model = tree->get<Model>("environment/model");
  Vector a = constant({0.3, -0.2, 0.5, 1.0, 0}), b = a, na, nb;
  b.head(4) = -b.head(4);
  for (int k = 0; k < 100; ++k) {
    const double u = std::cos(0.2 * k);
    model->step(a, constant({u}), &na);
    model->step(b, constant({-u}), &nb);
    a = na;
    b = nb;
  }
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(a[i], -b[i], 1e-9) << i;
}

TEST(AcrobotDynamics, VelocityLimitsStopFurtherAcceleration) {
  auto tree = build(yaml());
  const auto* dyn = tree->get<Dynamics>("environment/model/dynamics");
  // States beyond both velocity limits: the acceleration pushing further out is cut.
  for (double t1 : {0.5, 1.5, 2.5, -1.0}) {
    const Vector fast = constant({t1, 0.3, 4 * M_PI + 0.1, 9 * M_PI + 0.1, 0});
    const Vector xd = derivative(*dyn, fast, constant({1}));
    EXPECT_LE(xd[2], 0);
    EXPECT_LE(xd[3], 0);
    const Vector slow = -fast;
    const Vector xs = derivative(*dyn, constant({-t1, -0.3, -4 * M_PI - 0.1, -9 * M_PI - 0.1, 0}),
                                 constant({-1}));
    EXPECT_GE(xs[2], 0);
    EXPECT_GE(xs[3], 0);
    (void)slow;
  }
}

TEST(AcrobotBalancing, StartFailureRewardAndTimeout) {
  auto tree = build(yaml(), 3);
  auto* task = tree->get<Task>("environment/task");
  Vector s;
  for (int test : {0, 1}) {
    for (int k = 0; k < 50; ++k) {
      task->start(test, &s);
      EXPECT_LE(std::fabs(s[0] - M_PI), 0.005);
      EXPECT_LE(std::fabs(s[1]), 0.005);
      EXPECT_EQ(s[2], 0);
      EXPECT_EQ(s[4], 0);
    }
  }
  const double d12 = 12 * M_PI / 180;
  Observation obs;
  int terminal;
  task->observe(constant({M_PI + d12 - 1e-9, 0, 0, 0, 20}), &obs, &terminal);
  EXPECT_EQ(terminal, kContinue);
  task->observe(constant({M_PI, -d12 - 1e-9, 0, 0, 0}), &obs, &terminal);
  EXPECT_EQ(terminal, kAbsorbing);
  task->observe(constant({M_PI, 0, 0, 0, 20.0001}), &obs, &terminal);
  EXPECT_EQ(terminal, kTimeout);
  double r;
  task->evaluate(s, constant({0}), constant({M_PI, 0, 0, 0, 0}), &r);
  EXPECT_EQ(r, 1);
  task->evaluate(s, constant({0}), constant({M_PI + 0.3, 0, 0, 0, 0}), &r);
  EXPECT_EQ(r, 0);
  EXPECT_TRUE(provided(*tree, "environment/task/observation_max")
                  .isApprox(constant({M_PI + d12, d12, 0.6, 1.1})));
}

TEST(AcrobotRegulator, NormalizedAnglesInObservationAndReward) {
  auto tree = build(yaml("task/acrobot/regulator"));
  auto* task = tree->get<Task>("environment/task");
  Vector s;
  task->start(1, &s);
  EXPECT_TRUE(s.isApprox(constant({M_PI, 0, 0, 0, 0})));
  Observation obs;
  int terminal;
  task->observe(constant({M_PI + 0.1, 2 * M_PI + 0.2, 1, 2, 0}), &obs, &terminal);
  EXPECT_NEAR(obs.v[0], -M_PI + 0.1, 1e-12);
  EXPECT_NEAR(obs.v[1], 0.2, 1e-12);
  double r;
  // Reward on the normalized previous state: e1 = n(pi - 0.1) - pi = -0.1, e2 = 0.2.
  task->evaluate(constant({M_PI - 0.1, 0.2, 0, 0, 0}), constant({0.5}), s, &r);
  EXPECT_NEAR(r, -0.5 * (0.01 + 0.04) - 0.5 * 0.01 * 0.25, 1e-12);
  task->observe(constant({0, 0, 0, 0, 20.001}), &obs, &terminal);
  EXPECT_EQ(terminal, kTimeout);
  const Configuration& c = task->configuration();
  EXPECT_TRUE(c.get<Vector>("stddev").isApprox(constant({0.005, 0.005, 0, 0})));
  EXPECT_DOUBLE_EQ(c.get<double>("timeout"), 20);
}

}  // namespace
}  // namespace grl::testing
