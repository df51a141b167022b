// Observation models: the fixed model predicts exactly what the environment does, its Jacobian
// matches central differences of an independent simulation, and the learned models predict
// from the transitions predictor/model stores (differential and wrapped dimensions, failures
// where the model knows nothing).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "grl/environments/environment.h"
#include "grl/observation_models/observation_model.h"
#include "grl/predictors/predictor.h"
#include "solvers/model_test_util.h"
#include "support/test_util.h"

namespace grl::testing {
namespace {

const char* kSwingup = R"(
model: {type: model/dynamical, control_step: 0.03, integration_steps: 5, dynamics: {type: dynamics/pendulum}}
task: {type: task/pendulum/swingup, timeout: 2.99}
env: {type: environment/modeled, model: model, task: task}
om: {type: observation_model/fixed, jacobian_step: 0.001, model: model, task: task}
)";

Vector vec2(double a, double b) {
  Vector v(2);
  v << a, b;
  return v;
}

TEST(FixedObservationModel, PredictsExactlyWhatTheEnvironmentDoes) {
  auto tree = build(kSwingup);
  auto* env = tree->get<Environment>("env");
  auto* om = tree->get<ObservationModel>("om");
  Observation obs, next, predicted;
  env->start(0, &obs);
  const double actions[] = {3, 3, -3, 0, 5, -2, 3, 3};  // 5 is clipped by the task
  for (double a : actions) {
    const Vector u = Vector::Constant(1, a);
    double r_model = 0, r_env = 0;
    int t_model = 0, t_env = 0;
    const double tau = om->step(obs, u, &predicted, &r_model, &t_model);
    env->step(u, &next, &r_env, &t_env);
    EXPECT_EQ(tau, 1.0);
    ASSERT_EQ(predicted.v.size(), 2);
    EXPECT_NEAR(predicted.v[0], next.v[0], 1e-12);
    EXPECT_NEAR(predicted.v[1], next.v[1], 1e-12);
    EXPECT_NEAR(r_model, r_env, 1e-9);
    obs = next;
  }
}

TEST(FixedObservationModel, ContinuousTimeReturnsTheControlStep) {
  auto tree = build(std::string(kSwingup) + "om2: {type: observation_model/fixed, model: model, task: task, discrete_time: 0}\n");
  Observation obs, next;
  obs.v = vec2(M_PI, 0);
  double r = 0;
  int t = 0;
  EXPECT_NEAR(tree->get<ObservationModel>("om2")->step(obs, Vector::Zero(1), &next, &r, &t), 0.03, 1e-15);
}

TEST(FixedObservationModel, JacobianMatchesCentralDifferencesOfAnIndependentSimulation) {
  auto tree = build(kSwingup);
  auto* om = tree->get<ObservationModel>("om");
  Observation obs;
  obs.v = vec2(2.0, 1.5);  // swing-up observation: phi = theta + pi
  const Vector u = Vector::Constant(1, 0.7);
  Matrix J;
  Vector g;
  ASSERT_TRUE(om->linearize(obs, u, &J, &g));
  ASSERT_EQ(J.rows(), 2);
  ASSERT_EQ(J.cols(), 3);
  const double h = 0.001;
  for (int j = 0; j < 3; ++j) {
    double xp[2] = {2.0 - M_PI, 1.5}, xm[2] = {2.0 - M_PI, 1.5}, up = 0.7, um = 0.7, fp[2], fm[2];
    if (j < 2) {
      xp[j] += h / 2;
      xm[j] -= h / 2;
    } else {
      up += h / 2;
      um -= h / 2;
    }
    pendulum_step(xp, up, fp);
    pendulum_step(xm, um, fm);
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(J(i, j), (fp[i] - fm[i]) / h, 1e-7 * (1 + std::fabs(J(i, j)))) << i << j;
  }
  // d reward / d u = -2 u (the reward is -5 a^2 - 0.1 w'^2 - u^2 on the next state and the action)
  // plus the effect of u on the next state.
  EXPECT_TRUE(std::isfinite(g[2]));
  Matrix H;
  ASSERT_TRUE(om->reward_hessian(obs, u, &H));
  EXPECT_DOUBLE_EQ(H(0, 0), -5);
  EXPECT_DOUBLE_EQ(H(1, 1), -0.1);
  EXPECT_DOUBLE_EQ(H(2, 2), -1);
}

TEST(FixedObservationModel, RegulatorHessianIsMinusQAndR) {
  auto tree = build(R"(
model: {type: model/dynamical, control_step: 0.03, dynamics: {type: dynamics/pendulum}}
task: {type: task/pendulum/regulator, q: [2, 0.5], r: [0.1]}
om: {type: observation_model/fixed, model: model, task: task}
)");
  Observation obs;
  obs.v = vec2(0.1, 0);
  Matrix H;
  ASSERT_TRUE(tree->get<ObservationModel>("om")->reward_hessian(obs, Vector::Zero(1), &H));
  Matrix expected = Matrix::Zero(3, 3);
  expected.diagonal() << -2, -0.5, -0.1;
  EXPECT_TRUE(H.isApprox(expected)) << H;
}

// A learned model of the pendulum from random transitions of the real one.
const char* kLearned = R"(
model: {type: model/dynamical, control_step: 0.03, integration_steps: 5, dynamics: {type: dynamics/pendulum}}
task: {type: task/pendulum/swingup, timeout: 2.99}
om: {type: observation_model/fixed, model: model, task: task}
samples: {type: projector/sample/ann, samples: 20000, neighbors: 10, interval: 100, incremental: 1, inputs: 3}
llr: {type: representation/llr, order: 1, outputs: 4, projector: samples}
learner: {type: predictor/model, differential: [1, 1], wrapping: [6.283185307179586, 0], projector: samples, representation: llr}
learned: {type: observation_model/approximated, control_step: 0.03, differential: [1, 1], wrapping: [6.283185307179586, 0],
          observation_min: task/observation_min, observation_max: task/observation_max, stddev_limit: 0.05,
          projector: samples, representation: llr}
coarse: {type: observation_model/approximated, jacobian_step: 0.05, control_step: 0.03, differential: [1, 1],
         wrapping: [6.283185307179586, 0], observation_min: task/observation_min, observation_max: task/observation_max,
         stddev_limit: 0.05, projector: samples, representation: llr}
reward: {type: observation_model/fixed_reward, control_step: 0.03, differential: [1, 1], wrapping: [6.283185307179586, 0],
         observation_min: task/observation_min, observation_max: task/observation_max,
         projector: samples, representation: llr, task: task}
)";

TEST(ApproximatedObservationModel, PredictsNothingBeforeLearningAndThePendulumAfter) {
  auto tree = build(kLearned, 3);
  auto* truth = tree->get<ObservationModel>("om");
  auto* learned = tree->get<ObservationModel>("learned");
  auto* reward_model = tree->get<ObservationModel>("reward");
  auto* learner = tree->get<Predictor>("learner");
  Observation obs, next;
  obs.v = vec2(1, 0);
  double r = 0;
  int terminal = 0;
  EXPECT_EQ(learned->step(obs, Vector::Zero(1), &next, &r, &terminal), 0);
  EXPECT_EQ(next.v.size(), 0) << "no samples: no prediction";

  Rng rng(7);
  Transition t;
  for (int i = 0; i < 20000; ++i) {
    t.prev_obs = vec2(rng.uniform(0, 2 * M_PI), rng.uniform(-10, 10));
    t.prev_action = Vector::Constant(1, rng.uniform(-3, 3));
    obs.v = t.prev_obs;
    t.tau = truth->step(obs, t.prev_action, &next, &t.reward, &terminal);
    t.obs = next.v;
    t.terminal = false;
    learner->update(t);
  }
  learner->finalize();
  double err = 0, reward_err = 0;
  int predicted = 0;
  for (int i = 0; i < 200; ++i) {
    obs.v = vec2(rng.uniform(0.5, 2 * M_PI - 0.5), rng.uniform(-8, 8));
    const Vector u = Vector::Constant(1, rng.uniform(-3, 3));
    Observation want, got, got2;
    double rw = 0, rg = 0, rg2 = 0;
    truth->step(obs, u, &want, &rw, &terminal);
    const double tau = learned->step(obs, u, &got, &rg, &terminal);
    if (got.v.size() == 0) continue;
    ++predicted;
    EXPECT_EQ(tau, 1.0);
    EXPECT_EQ(terminal, 0);
    err += (got.v - want.v).cwiseAbs().maxCoeff();
    reward_err += std::fabs(rg - rw);
    reward_model->step(obs, u, &got2, &rg2, &terminal);
    ASSERT_EQ(got2.v.size(), 2);
    EXPECT_NEAR(got2.v[0], got.v[0], 1e-12);
    // fixed_reward evaluates the task's reward on the predicted next state exactly
    double a = std::fmod(std::fabs(got2.v[0] - M_PI), 2 * M_PI);
    if (a > M_PI) a -= 2 * M_PI;
    EXPECT_NEAR(rg2, -5 * a * a - 0.1 * got2.v[1] * got2.v[1] - u[0] * u[0], 1e-9);
  }
  ASSERT_GT(predicted, 150);
  // Mean errors; one control step moves the velocity by up to about 3.6 rad/s.
  EXPECT_LT(err / predicted, 0.06);
  EXPECT_LT(reward_err / predicted, 0.3);

  // Jacobian estimation through the learned model (central differences of its predictions)
  // approximates the true model's at a few points, roughly: the local linear fits of 10
  // neighbours give entries within about 50% (seed 3: at most 0.48 relative to |true| + 0.1).
  // It needs a difference step wider than the neighbour spacing: with the default 0.001 a change
  // of neighbours inside the difference can flip the sign of an entry.
  double worst = 0;
  for (const auto& [phi, omega, u] : {std::tuple{2.0, 1.0, 0.0}, std::tuple{4.0, -3.0, 1.0}, std::tuple{1.0, 5.0, -2.0}}) {
    Observation at;
    at.v = vec2(phi, omega);
    const Vector a = Vector::Constant(1, u);
    Matrix want, got;
    ASSERT_TRUE(truth->linearize(at, a, &want));
    ASSERT_TRUE(tree->get<ObservationModel>("coarse")->linearize(at, a, &got)) << phi << " " << omega;
    ASSERT_EQ(got.rows(), 2);
    ASSERT_EQ(got.cols(), 3);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 3; ++j) worst = std::max(worst, std::fabs(got(i, j) - want(i, j)) / (std::fabs(want(i, j)) + 0.1));
  }
  EXPECT_LT(worst, 0.6) << "largest relative Jacobian error " << worst;
}

TEST(ApproximatedObservationModel, WrapsDifferentialDimensionsAcrossTheBoundary) {
  auto tree = build(kLearned, 3);
  auto* learned = tree->get<ObservationModel>("learned");
  auto* learner = tree->get<Predictor>("learner");
  // The same transition seen many times just below 2 pi: +0.2 in angle wraps to just above 0.
  Transition t;
  t.prev_obs = vec2(2 * M_PI - 0.1, 6);
  t.prev_action = Vector::Zero(1);
  t.obs = vec2(0.1, 6);
  t.reward = -1;
  for (int i = 0; i < 20; ++i) learner->update(t);
  learner->finalize();
  Observation obs, next;
  obs.v = t.prev_obs;
  double r = 0;
  int terminal = 0;
  learned->step(obs, Vector::Zero(1), &next, &r, &terminal);
  ASSERT_EQ(next.v.size(), 2);
  EXPECT_NEAR(next.v[0], 0.1, 1e-6);
  EXPECT_NEAR(next.v[1], 6, 1e-6);
  EXPECT_NEAR(r, -1, 1e-6);
}

// Where the stored neighbours disagree about the outcome (the model does not know the region), a
// prediction whose spread exceeds stddev_limit times the observation range fails; a looser limit
// predicts the neighbours' average.
TEST(ApproximatedObservationModel, RefusesPredictionsWhoseNeighboursDisagreeBeyondTheLimit) {
  auto tree = build(std::string(kLearned) + R"(
loose: {type: observation_model/approximated, control_step: 0.03, differential: [1, 1], wrapping: [6.283185307179586, 0],
        observation_min: task/observation_min, observation_max: task/observation_max, stddev_limit: 0.5,
        projector: samples, representation: llr}
)", 3);
  auto* strict = tree->get<ObservationModel>("learned");  // stddev_limit 0.05
  auto* loose = tree->get<ObservationModel>("loose");
  auto* learner = tree->get<Predictor>("learner");
  // Next to (1, 0) the velocity went up by 10 or down by 10 rad/s, alternately: a spread of 10
  // rad/s against a velocity range of 24 pi (limits 3.8 and 37.7 rad/s).
  Transition t;
  for (int i = 0; i < 40; ++i) {
    t.prev_obs = vec2(1 + 0.001 * i, 0);
    t.prev_action = Vector::Zero(1);
    t.obs = vec2(1 + 0.001 * i, i % 2 ? 10 : -10);
    t.reward = -1;
    learner->update(t);
  }
  learner->finalize();
  Observation obs, next;
  obs.v = vec2(1.02, 0);
  double r = 0;
  int terminal = 0;
  strict->step(obs, Vector::Zero(1), &next, &r, &terminal);
  EXPECT_EQ(next.v.size(), 0) << "neighbours 20 rad/s apart are no prediction within 0.05 of the range";
  loose->step(obs, Vector::Zero(1), &next, &r, &terminal);
  ASSERT_EQ(next.v.size(), 2);
  EXPECT_NEAR(next.v[0], 1.02, 0.01);
  EXPECT_LT(std::fabs(next.v[1]), 10);
}

TEST(ApproximatedObservationModel, RejectsARepresentationOfTheWrongSize) {
  const std::string error = build_error(R"(
task: {type: task/pendulum/swingup}
samples: {type: projector/sample/ann, inputs: 3}
llr: {type: representation/llr, outputs: 3, projector: samples}
learned: {type: observation_model/approximated, observation_min: task/observation_min,
          observation_max: task/observation_max, projector: samples, representation: llr}
)");
  EXPECT_NE(error.find("|S|+2"), std::string::npos) << error;
}

}  // namespace
}  // namespace grl::testing
