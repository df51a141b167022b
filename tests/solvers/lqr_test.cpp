// solver/lqr: the gain equals an independently computed Riccati solution (the discrete Riccati
// recursion iterated to convergence on a Jacobian of an independent pendulum simulation), and
// the closed loop drives the regulators to their goal.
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
Vector closed_loop(const std::string& cfg, double* ret, int* steps) {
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
  GRL_REQUIRE_REGISTERED("mapping/policy/parameterized/state_feedback");
  double ret = 0;
  int steps = 0;
  const Vector final = closed_loop("cfg/pendulum/lqr.yaml", &ret, &steps);
  EXPECT_EQ(steps, 101);
  EXPECT_LT(std::fabs(final[0]), 1e-3);
  EXPECT_LT(std::fabs(final[1]), 1e-2);
  EXPECT_GT(ret, -1.0);  // 1/2 sum of theta^2 over the decay from 0.1 rad
}

TEST(Lqr, Flyer2dRegulatorClosedLoopConverges) {
  GRL_REQUIRE_REGISTERED("mapping/policy/parameterized/state_feedback");
  GRL_REQUIRE_REGISTERED("task/flyer2d/regulator");
  double ret = 0;
  int steps = 0;
  const Vector final = closed_loop("cfg/flyer2d/lqr.yaml", &ret, &steps);
  ASSERT_EQ(final.size(), 6);
  EXPECT_LT(final.head(3).cwiseAbs().maxCoeff(), 0.02) << final.transpose();
}

TEST(Lqr, CartPoleRegulatorClosedLoopConverges) {
  GRL_REQUIRE_REGISTERED("mapping/policy/parameterized/state_feedback");
  GRL_REQUIRE_REGISTERED("task/cart_pole/regulator");
  double ret = 0;
  int steps = 0;
  const Vector final = closed_loop("cfg/cart_pole/lqr.yaml", &ret, &steps);
  ASSERT_EQ(final.size(), 4);
  EXPECT_LT(final.cwiseAbs().maxCoeff(), 0.02) << final.transpose();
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
