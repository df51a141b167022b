// solver/lqr: the gain equals an independently computed Riccati solution (the discrete Riccati
// recursion iterated to convergence on a Jacobian of an independent pendulum simulation), and
// the closed loop drives the regulators to their goal; the gains of the cart-pole and flyer2d
// sample configurations equal the Riccati recursion on Jacobians of independent simulations.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "grl/agents/agent.h"
#include "grl/core/tree.h"
#include "grl/environments/environment.h"
#include "grl/experiments/experiment.h"
#include "grl/observation_models/observation_model.h"
#include "grl/solvers/solver.h"
#include "solvers/model_test_util.h"
#include "support/test_util.h"

namespace grl::testing {
namespace {

const char* kPendulumRegulator = R"(
model: {type: model/dynamical, control_step: 0.03, integration_steps: 5, dynamics: {type: dynamics/pendulum}}
task: {type: task/pendulum/regulator, start: [0.1, 0], goal: [0, 0], q: [1, 0], r: [0.01], timeout: 3}
om: {type: observation_model/fixed, jacobian_step: 0.001, model: model, task: task}
)";

// Jacobian of the pendulum step at the upright rest state by central differences (h = 1e-6).
void independent_linearization(Matrix* A, Matrix* B) {
  const double h = 1e-6;
  A->resize(2, 2);
  B->resize(2, 1);
  for (int j = 0; j < 3; ++j) {
    double xp[2] = {0, 0}, xm[2] = {0, 0}, up = 0, um = 0, fp[2], fm[2];
    if (j < 2) {
      xp[j] += h;
      xm[j] -= h;
    } else {
      up += h;
      um -= h;
    }
    pendulum_step(xp, up, fp);
    pendulum_step(xm, um, fm);
    for (int i = 0; i < 2; ++i) {
      const double d = (fp[i] - fm[i]) / (2 * h);
      if (j < 2) (*A)(i, j) = d; else (*B)(i, 0) = d;
    }
  }
}

// P <- Q + A'PA - A'PB (R + B'PB)^-1 B'PA until it stops changing; K = (R + B'PB)^-1 B'PA.
Matrix riccati_recursion_gain(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R) {
  Matrix P = Q;
  for (int it = 0; it < 100000; ++it) {
    const Matrix S = R + B.transpose() * P * B;
    const Matrix next = Q + A.transpose() * P * A -
                        A.transpose() * P * B * S.inverse() * B.transpose() * P * A;
    const double change = (next - P).cwiseAbs().maxCoeff();
    P = next;
    if (change < 1e-13 * P.cwiseAbs().maxCoeff()) break;
  }
  return (R + B.transpose() * P * B).inverse() * B.transpose() * P * A;
}

TEST(Lqr, PendulumGainMatchesAnIndependentRiccatiRecursion) {
  auto tree = build(kPendulumRegulator);
  auto* model = tree->get<ObservationModel>("om");
  ProbeStateFeedback probe;
  Vector x0 = Vector::Zero(2), u0 = Vector::Zero(1);
  auto solver = build_by_hand<Solver>("solver/lqr", {{"operating_state", x0}, {"operating_action", u0},
                                                     {"model", model}, {"policy", &probe}});
  ASSERT_GE(probe.calls, 1) << "the solution is computed at configuration time";
  Observation obs;
  obs.v = Vector::Zero(2);
  EXPECT_TRUE(solver->solve(obs));

  Matrix A, B;
  independent_linearization(&A, &B);
  Matrix Q = Matrix::Zero(2, 2), R = Matrix::Constant(1, 1, 0.01);
  Q(0, 0) = 1;  // Hessian of -1/2 q e^2 is -q
  const Matrix K = riccati_recursion_gain(A, B, Q, R);
  ASSERT_EQ(probe.gains.rows(), 1);
  ASSERT_EQ(probe.gains.cols(), 2);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(probe.gains(0, i), K(0, i), 1e-4 * std::fabs(K(0, i))) << i;
  // u = L (x0 - x) pushes back against the fall: a positive angle gets a negative voltage.
  EXPECT_GT(probe.gains(0, 0), 0);
  EXPECT_NEAR(probe.u0[0], 0, 1e-12) << "upright is an equilibrium: no feed-forward";
  EXPECT_TRUE(probe.x0.isApprox(x0));

  // The gain stabilises the independent simulation from 0.1 rad.
  double x[2] = {0.1, 0}, next[2];
  for (int k = 0; k < 100; ++k) {
    const double u = std::clamp(-(K(0, 0) * x[0] + K(0, 1) * x[1]), -3.0, 3.0);
    pendulum_step(x, u, next);
    x[0] = next[0];
    x[1] = next[1];
  }
  EXPECT_LT(std::fabs(x[0]), 1e-3);
}

TEST(Lqr, FeedForwardHoldsAnOffCentreOperatingPoint) {
  // At 0.2 rad the pendulum only stays put with a constant voltage: m g l sin(0.2) = K/R u.
  auto tree = build(kPendulumRegulator);
  ProbeStateFeedback probe;
  Vector x0(2), u0 = Vector::Zero(1);
  x0 << 0.2, 0;
  build_by_hand<Solver>("solver/lqr", {{"operating_state", x0}, {"operating_action", u0},
                                       {"model", tree->get<ObservationModel>("om")}, {"policy", &probe}});
  const double expected = -0.055 * 9.81 * 0.042 * std::sin(0.2) / (0.0536 / 9.5);
  EXPECT_NEAR(probe.u0[0], expected, 1e-3 * std::fabs(expected));
}

// Runs the first test episode of `cfg` by hand; returns the final observation and the return.
Vector closed_loop(const std::string& cfg, double* ret, int* steps, const std::string& interval = "") {
  ConfigTree::Options options;
  options.seed = 1;
  options.seed_given = true;
  ConfigTree tree(options);
  tree.load_file(source_path(cfg));
  tree.override_value("experiment/output", "''");
  if (!interval.empty()) tree.override_value("experiment/agent/interval", interval);
  tree.instantiate();
  auto* env = tree.get<Environment>("experiment/environment");
  auto* agent = tree.get<Agent>("experiment/test_agent");
  Observation obs;
  Action action;
  env->start(1, &obs);
  agent->start(obs, &action);
  *ret = 0;
  *steps = 0;
  int terminal = 0;
  while (terminal == 0) {
    double r = 0;
    const double tau = env->step(action.v, &obs, &r, &terminal);
    *ret += r;
    ++*steps;
    if (terminal == 2) {
      agent->end(tau, obs, r);
    } else {
      agent->step(tau, obs, r, &action);
    }
  }
  return obs.v;
}

TEST(Lqr, PendulumRegulatorClosedLoopConverges) {
  double ret = 0;
  int steps = 0;
  const Vector final = closed_loop("cfg/pendulum/lqr.yaml", &ret, &steps);
  EXPECT_EQ(steps, 101);
  EXPECT_LT(std::fabs(final[0]), 1e-3);
  EXPECT_LT(std::fabs(final[1]), 1e-2);
  EXPECT_GT(ret, -1.0);  // 1/2 sum of theta^2 over the decay from 0.1 rad
}

// agent/solver with interval 0 solves over and over in a background thread while it acts; the
// LQR solution does not change, so the closed loop is the same.
TEST(Lqr, PendulumRegulatorWithAsynchronousSolvingConverges) {
  double ret = 0;
  int steps = 0;
  const Vector final = closed_loop("cfg/pendulum/lqr.yaml", &ret, &steps, "0");
  EXPECT_EQ(steps, 101);
  EXPECT_LT(std::fabs(final[0]), 1e-3);
  EXPECT_GT(ret, -1.0);
}

TEST(Lqr, Flyer2dRegulatorClosedLoopConverges) {
  double ret = 0;
  int steps = 0;
  const Vector final = closed_loop("cfg/flyer2d/lqr.yaml", &ret, &steps);
  ASSERT_EQ(final.size(), 6);
  EXPECT_LT(final.head(3).cwiseAbs().maxCoeff(), 0.02) << final.transpose();
}

TEST(Lqr, CartPoleRegulatorClosedLoopConverges) {
  double ret = 0;
  int steps = 0;
  const Vector final = closed_loop("cfg/cart_pole/lqr.yaml", &ret, &steps);
  ASSERT_EQ(final.size(), 4);
  EXPECT_LT(final.cwiseAbs().maxCoeff(), 0.02) << final.transpose();
}

// Independent continuous-time dynamics (environment facts 2 and 10) for the regulator gains.
using Derivative = void (*)(const Vector& s, const Vector& u, Vector* d);

void cart_pole_derivative(const Vector& s, const Vector& u, Vector* d) {
  // s = [x, theta, xd, omega]; classic cart-pole, m_c = 1, m_p = 0.1, l = 0.5, g = 9.8.
  const double g = 9.8, mp = 0.1, M = 1.1, l = 0.5;
  const double th = s[1], w = s[3];
  const double temp = (u[0] + mp * l * w * w * std::sin(th)) / M;
  const double thdd = (g * std::sin(th) - std::cos(th) * temp) / (l * (4.0 / 3 - mp * std::cos(th) * std::cos(th) / M));
  const double xdd = temp - mp * l * thdd * std::cos(th) / M;
  *d = Vector(4);
  *d << s[2], w, xdd, thdd;
}

void flyer2d_derivative(const Vector& s, const Vector& u, Vector* d) {
  // s = [x, y, theta, xd, yd, thetad]; thrust 1 + u1 + u2, m = 0.1, l = 0.1, I = m 4 l^2 / 12.
  const double m = 0.1, g = 9.81, l = 0.1, I = m * 4 * l * l / 12;
  const double T = 1 + u[0] + u[1];
  *d = Vector(6);
  *d << s[3], s[4], s[5], -T * std::sin(s[2]) / m, T * std::cos(s[2]) / m - g, (u[1] - u[0]) * l / I;
}

// One control step of `dt` by `substeps` RK4 steps.
Vector rk4_step(Derivative f, const Vector& x, const Vector& u, double dt, int substeps) {
  Vector s = x, k1, k2, k3, k4;
  const double h = dt / substeps;
  for (int i = 0; i < substeps; ++i) {
    f(s, u, &k1);
    f(s + h / 2 * k1, u, &k2);
    f(s + h / 2 * k2, u, &k3);
    f(s + h * k3, u, &k4);
    s += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return s;
}

// [A B] of the control step at (0, 0) by central differences (h = 1e-6).
void linearize_at_zero(Derivative f, int n, int m, double dt, Matrix* A, Matrix* B) {
  const double h = 1e-6;
  A->resize(n, n);
  B->resize(n, m);
  for (int j = 0; j < n + m; ++j) {
    Vector xp = Vector::Zero(n), xm = Vector::Zero(n), up = Vector::Zero(m), um = Vector::Zero(m);
    if (j < n) {
      xp[j] += h;
      xm[j] -= h;
    } else {
      up[j - n] += h;
      um[j - n] -= h;
    }
    const Vector d = (rk4_step(f, xp, up, dt, 5) - rk4_step(f, xm, um, dt, 5)) / (2 * h);
    if (j < n) A->col(j) = d; else B->col(j - n) = d;
  }
}

// The gains the solver wrote into the sample configuration's policy (outputs x inputs) after
// the first episode start, next to the independently computed ones.
void expect_sample_gains_match(const std::string& cfg, Derivative f, const Vector& q, const Vector& r) {
  ConfigTree::Options options;
  options.seed = 1;
  options.seed_given = true;
  ConfigTree tree(options);
  tree.load_file(source_path(cfg));
  tree.override_value("experiment/output", "''");
  tree.instantiate();
  auto* env = tree.get<Environment>("experiment/environment");
  auto* agent = tree.get<Agent>("experiment/test_agent");
  Observation obs;
  Action action;
  env->start(1, &obs);
  agent->start(obs, &action);
  auto* policy = tree.get<StateFeedbackPolicy>("experiment/agent/policy");
  ASSERT_NE(policy, nullptr);
  const int n = static_cast<int>(q.size()), m = static_cast<int>(r.size());
  const Vector p = policy->params();
  ASSERT_EQ(p.size(), n * m);
  Matrix A, B;
  linearize_at_zero(f, n, m, 0.05, &A, &B);
  const Matrix K = riccati_recursion_gain(A, B, q.asDiagonal(), r.asDiagonal());
  ASSERT_GT(K.cwiseAbs().maxCoeff(), 0.1) << "a gain that does something";
  for (int i = 0; i < n; ++i)
    for (int o = 0; o < m; ++o)
      EXPECT_NEAR(p[i * m + o], K(o, i), 1e-3 * K.cwiseAbs().maxCoeff()) << "output " << o << ", input " << i;
}

TEST(Lqr, CartPoleGainMatchesAnIndependentRiccatiRecursion) {
  Vector q(4), r(1);
  q << 1, 1, 0, 0;
  r << 0.01;
  expect_sample_gains_match("cfg/cart_pole/lqr.yaml", cart_pole_derivative, q, r);
}

TEST(Lqr, Flyer2dGainMatchesAnIndependentRiccatiRecursion) {
  Vector q(6), r(2);
  q << 1, 1, 1, 0, 0, 0;
  r << 0.01, 0.01;
  expect_sample_gains_match("cfg/flyer2d/lqr.yaml", flyer2d_derivative, q, r);
}

TEST(Lqr, RefusesAStateFeedbackOfTheWrongKind) {
  auto tree = build(kPendulumRegulator);
  Vector x0 = Vector::Zero(2), u0 = Vector::Zero(1);
  EXPECT_THROW(build_by_hand<Solver>("solver/lqr", {{"operating_state", x0}, {"operating_action", u0},
                                                    {"model", tree->get<ObservationModel>("om")},
                                                    {"policy", tree->get<Configurable>("task")}}),
               ConfigError);
}

}  // namespace
}  // namespace grl::testing
