// Swimmer: dynamics against the facts' matrix formulas, rest, symmetry and the reaching task
// (environment facts, section 11).
#include <Eigen/Dense>
#include <cmath>

#include "environments/env_test_util.h"

namespace grl::testing {
namespace {

// The facts' formulas written with whole matrices (the component uses element loops).
Vector swimmer(const Vector& x, const Vector& u, int d) {
  const double k1 = 7.5, k2 = 0.3;
  Vector m = Vector::Ones(d), l = Vector::Ones(d),
         I = (m.array() * l.array().square() / 12).matrix();
  Matrix Q = -Matrix::Identity(d, d), A = Matrix::Identity(d, d);
  for (int i = 0; i + 1 < d; ++i) Q(i, i + 1) = A(i, i + 1) = 1;
  Q.row(d - 1) = m.transpose();
  A(d - 1, d - 1) = 0;
  const Matrix P = Q.inverse() * A * l.asDiagonal() / 2;
  Matrix U = Matrix::Identity(d, d);
  for (int i = 0; i + 1 < d; ++i) U(i + 1, i) = -1;
  U = U.leftCols(d - 1).eval();
  const Matrix G = P.transpose() * m.asDiagonal() * P;
  const Vector th = x.segment(2, d), w = x.segment(d + 4, d);
  const Vector c = th.array().cos().matrix(), s = th.array().sin().matrix();
  auto D = [](const Vector& v) { return Matrix(v.asDiagonal()); };
  const Vector Vx = (P * (w.array() * -s.array()).matrix()).array() + x[d + 2];
  const Vector Vy = (P * (w.array() * c.array()).matrix()).array() + x[d + 3];
  const Vector Vn = (-s.array() * Vx.array() + c.array() * Vy.array()).matrix();
  const Vector Vt = (c.array() * Vx.array() + s.array() * Vy.array()).matrix();
  const double ax = -(k1 * Vn.dot(-s) + k2 * Vt.dot(c)) / m.sum();
  const double ay = -(k1 * Vn.dot(c) + k2 * Vt.dot(s)) / m.sum();
  const Matrix X = D(-s) * G * D(c) + D(c) * G * D(s);
  const Matrix Y = D(c) * G * D(-s) + D(s) * G * D(c);
  const Vector E1 = (X * D(w) + D(w) * Y) * w;
  const Matrix E3 = D(I) + D(s) * G * D(s) + D(c) * G * D(c);
  const Vector E2 =
      -k1 * ((D(-s) * P.transpose() * D(-s) + D(c) * P.transpose() * D(c)) * D(l)) * Vn -
      k1 * (l.array().cube() * w.array()).matrix() / 12 -
      k2 * ((D(-s) * P.transpose() * D(c) + D(c) * P.transpose() * D(s)) * D(l)) * Vt;
  const Vector acc = E3.inverse() * (E1 + E2 + U * u);
  Vector xd(2 * d + 5);
  xd << x[d + 2], x[d + 3], w, ax, ay, acc, 1;
  return xd;
}

std::string yaml(int d, const std::string& task_extra = "") {
  return "environment:\n  type: environment/modeled\n  model:\n    type: model/dynamical\n"
         "    control_step: 0.05\n    integration_steps: 5\n    dynamics:\n      type: "
         "dynamics/swimmer\n"
         "      segments: " +
         std::to_string(d) +
         "\n  task:\n    type: task/swimmer/reaching\n"
         "    segments: " +
         std::to_string(d) + "\n" + task_extra;
}

TEST(SwimmerDynamics, DerivativeMatchesTheMatrixFormulas) {
  for (int d : {3, 4, 5, 6}) {  // 3-5 use fixed-size kernels, 6 the dynamic one
    auto tree = build(yaml(d));
    const auto* dyn = tree->get<Dynamics>("environment/model/dynamics");
    Vector x(2 * d + 5), u(d - 1);
    for (int i = 0; i < x.size(); ++i) x[i] = std::sin(1.7 * i + 0.3) * (i < 2 ? 5 : 1);
    for (int i = 0; i < u.size(); ++i) u[i] = 2 * std::cos(i + 0.5);
    const Vector got = derivative(*dyn, x, u), want = swimmer(x, u, d);
    for (int i = 0; i < x.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-10) << d << " " << i;
  }
}

TEST(SwimmerDynamics, StaysAtRestWithoutTorque) {
  auto tree = build(yaml(4));
  const auto* dyn = tree->get<Dynamics>("environment/model/dynamics");
  Vector x = Vector::Zero(13);
  x.segment(2, 4) << 0.3, -0.2, 0.5, 1.0;
  const Vector d = derivative(*dyn, x, Vector::Zero(3));
  EXPECT_LT(d.head(12).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(SwimmerDynamics, MirroredStateAndTorquesGiveMirroredTrajectories) {
  auto tree = build(yaml(3));
  auto* model = tree->get<Model>("environment/model");
  Vector a = Vector::Zero(11);
  a << 1, 2, 0.3, -0.2, 0.4, 0.1, -0.1, 0.5, 0.2, -0.3, 0;
  Vector b = a, na, nb;
  // Reflection y -> -y: y, angles, vy and angular rates change sign.
  for (int i : {1, 2, 3, 4, 6, 7, 8, 9}) b[i] = -b[i];
  for (int k = 0; k < 40; ++k) {
    const Vector u = constant({3 * std::sin(0.4 * k), 2 * std::cos(0.3 * k)});
    model->step(a, u, &na);
    model->step(b, -u, &nb);
    a = na;
    b = nb;
  }
  EXPECT_NEAR(a[0], b[0], 1e-9);
  EXPECT_NEAR(a[5], b[5], 1e-9);
  for (int i : {1, 2, 3, 4, 6, 7, 8, 9}) EXPECT_NEAR(a[i], -b[i], 1e-9) << i;
}

TEST(SwimmerReaching, TestStartObservationAndReward) {
  auto tree = build(yaml(3, "    randomization: 0.5\n"), 2);
  auto* task = tree->get<Task>("environment/task");
  Vector s;
  task->start(1, &s);  // test episodes are not randomized
  Vector want = Vector::Zero(11);
  want[0] = 15;
  EXPECT_TRUE(s.isApprox(want));
  Observation obs;
  int terminal;
  task->observe(s, &obs, &terminal);
  ASSERT_EQ(obs.v.size(), 9);
  // Straight swimmer along +x: segment centres at -1, 0, 1 from the CoM, nose at -1.5.
  EXPECT_NEAR(obs.v[0], -13.5, 1e-12);
  EXPECT_NEAR(obs.v[1], 0, 1e-12);
  double r;
  task->evaluate(s, constant({1, 2}), s, &r);
  EXPECT_NEAR(r, -225 / std::sqrt(226.0) - 0.01 * 5, 1e-12);
  task->start(0, &s);  // learning: randomized, but theta_1 and the angular rates are zero
  EXPECT_EQ(s[2], 0);
  EXPECT_EQ(s[7], 0);
  EXPECT_NEAR(std::hypot(s[0], s[1]), 15, 1e-12);
  task->observe(constant({0, 0, 0, 0, 2 * M_PI - 0.1, 0, 0, 0, 0, 0, 20.001}), &obs, &terminal);
  EXPECT_EQ(terminal, kTimeout);
  EXPECT_NEAR(obs.v[3], -0.1, 1e-12);  // relative angle wrapped
  EXPECT_EQ(provided(*tree, "environment/task/action_max").size(), 2);
  EXPECT_EQ(provided(*tree, "environment/task/observation_max")[0], 20);
}

// invert(): the observation is the state seen in the frame of segment 1, so the inverse (with
// theta_1 = 0) is the state rotated about the target: same observation, same distance of the
// centre of mass, and a model step from either gives the same next observation and reward.
TEST(SwimmerReaching, InvertGivesTheStateRotatedAboutTheTarget) {
  auto tree = build(yaml(3), 2);
  auto* task = tree->get<Task>("environment/task");
  auto* model = tree->get<Model>("environment/model");
  ASSERT_TRUE(task && model);
  const Vector s = constant({3, -4, 0.7, 1.1, 0.2, 0.3, -0.5, 0.4, -0.8, 1.2, 2.5});
  Observation obs, back;
  int terminal;
  task->observe(s, &obs, &terminal);
  Vector inv;
  ASSERT_TRUE(task->invert(obs, &inv, 2.5));
  ASSERT_EQ(inv.size(), 11);
  EXPECT_EQ(inv[2], 0);
  EXPECT_EQ(inv[10], 2.5);
  EXPECT_NEAR(std::hypot(inv[0], inv[1]), 5, 1e-12);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(inv[3 + i] - inv[2 + i], s[3 + i] - s[2 + i], 1e-12);
  task->observe(inv, &back, &terminal);
  EXPECT_LT((back.v - obs.v).cwiseAbs().maxCoeff(), 1e-12);
  const Vector u = constant({2, -3});
  Vector next_s, next_inv;
  model->step(s, u, &next_s);
  model->step(inv, u, &next_inv);
  Observation o1, o2;
  task->observe(next_s, &o1, &terminal);
  task->observe(next_inv, &o2, &terminal);
  EXPECT_LT((o1.v - o2.v).cwiseAbs().maxCoeff(), 1e-9);
  double r1, r2;
  task->evaluate(s, u, next_s, &r1);
  task->evaluate(inv, u, next_inv, &r2);
  EXPECT_NEAR(r1, r2, 1e-9);
  EXPECT_FALSE(task->invert(Observation{constant({1, 2}), Vector(), false}, &inv, 0));
}

}  // namespace
}  // namespace grl::testing
