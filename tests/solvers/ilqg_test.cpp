// solver/ilqg: on the pendulum regulator the optimised trajectory costs less than the LQR closed
// loop from the same start (with the same voltage limit), the feedback policy reproduces the
// predicted trajectory, and on the acrobot regulator iLQG's trajectory costs less than LQR's from
// the same start.
#include <gtest/gtest.h>

#include <cmath>

#include "grl/agents/agent.h"
#include "grl/core/tree.h"
#include "grl/environments/environment.h"
#include "grl/observation_models/observation_model.h"
#include "grl/signals/signal.h"
#include "grl/solvers/solver.h"
#include "solvers/model_test_util.h"
#include "support/test_util.h"

namespace grl::testing {
namespace {

std::unique_ptr<ConfigTree> load(const std::string& cfg) {
  ConfigTree::Options options;
  options.seed = 1;
  options.seed_given = true;
  auto tree = std::make_unique<ConfigTree>(options);
  tree->load_file(source_path(cfg));
  tree->override_value("experiment/output", "''");
  tree->instantiate();
  return tree;
}

// Return of the first test episode, by hand.
double episode(ConfigTree& tree, Vector* final = nullptr) {
  auto* env = tree.get<Environment>("experiment/environment");
  auto* agent = tree.get<Agent>("experiment/test_agent");
  Observation obs;
  Action action;
  env->start(1, &obs);
  agent->start(obs, &action);
  double ret = 0;
  int terminal = 0;
  while (terminal == 0) {
    double r = 0;
    const double tau = env->step(action.v, &obs, &r, &terminal);
    ret += r;
    if (terminal == 2) agent->end(tau, obs, r); else agent->step(tau, obs, r, &action);
  }
  if (final) *final = obs.v;
  return ret;
}

// The LQR closed loop from (theta0, 0) in the independent simulation, 101 steps of the regulator
// reward -(1/2 theta^2 + 1/2 0.01 u^2).

double lqr_return(double theta0) {
  auto tree = build(R"(
model: {type: model/dynamical, control_step: 0.03, integration_steps: 5, dynamics: {type: dynamics/pendulum}}
task: {type: task/pendulum/regulator, start: [0.1, 0], goal: [0, 0], q: [1, 0], r: [0.01], timeout: 3}
om: {type: observation_model/fixed, model: model, task: task}
)");
  ProbeStateFeedback probe;
  build_by_hand<Solver>("solver/lqr", {{"operating_state", Vector(Vector::Zero(2))}, {"operating_action", Vector(Vector::Zero(1))},
                                       {"model", tree->get<ObservationModel>("om")}, {"policy", &probe}});
  double x[2] = {theta0, 0}, next[2], ret = 0;
  for (int k = 0; k < 101; ++k) {
    const double u = std::clamp(-(probe.gains(0, 0) * x[0] + probe.gains(0, 1) * x[1]), -3.0, 3.0);
    ret -= 0.5 * x[0] * x[0] + 0.5 * 0.01 * u * u;
    pendulum_step(x, u, next);
    x[0] = next[0];
    x[1] = next[1];
  }
  return ret;
}

TEST(Ilqg, PendulumTrajectoryCostsLessThanLqrFromTheSameStart) {
  auto tree = load("cfg/pendulum/ilqg.yaml");
  Vector final;
  const double ilqg = episode(*tree, &final);
  // From 1 rad the 3 V limit cannot hold the pendulum (m g l sin 1 > 3 K / R): LQR lets it fall
  // through the bottom, iLQG plans a swing that brings it back up.
  const double lqr = lqr_return(1.0);
  EXPECT_GT(ilqg, lqr + 50) << "iLQG " << ilqg << ", LQR " << lqr;
  EXPECT_GT(ilqg, -70);  // stated bound
  EXPECT_LT(std::fabs(final[0]), 0.01);

  // The predicted trajectory is what the closed loop does (the model is the environment's).
  const Value* v = tree->value("experiment/agent/solver/trajectory");
  ASSERT_NE(v, nullptr);
  auto* signal = dynamic_cast<MatrixSignal*>(std::get<Configurable*>(*v));
  ASSERT_NE(signal, nullptr);
  const Matrix traj = signal->get();
  ASSERT_EQ(traj.rows(), 101);
  ASSERT_EQ(traj.cols(), 5);  // t, theta, omega, u, r
  EXPECT_NEAR(traj(0, 1), 1.0, 1e-12);
  double predicted = 0;
  for (int k = 0; k < 100; ++k) predicted += traj(k, 4);
  EXPECT_NEAR(predicted, ilqg, 0.02 * std::fabs(ilqg) + 1e-3);
}

TEST(Ilqg, AcrobotRegulatorBeatsLqr) {
  auto ilqg = load("cfg/acrobot/ilqg.yaml");
  auto lqr = load("cfg/acrobot/lqr.yaml");
  const double r_ilqg = episode(*ilqg), r_lqr = episode(*lqr);
  // Seed 1: iLQG about -5.8, LQR about -7.8 (both bring the acrobot to rest at the bottom).
  EXPECT_GT(r_ilqg, r_lqr + 1) << "iLQG " << r_ilqg << ", LQR " << r_lqr;
  EXPECT_GT(r_ilqg, -6.5);  // stated bound
}

}  // namespace
}  // namespace grl::testing
