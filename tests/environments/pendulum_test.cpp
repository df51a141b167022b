// dynamics/pendulum, task/pendulum/swingup and task/pendulum/regulator against the environment
// facts (section 1): an independent RK4 of the equations of motion, observation wrapping,
// rewards at chosen states, episode lengths, start states and provided ranges.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "grl/core/rng.h"
#include "grl/environments/environment.h"
#include "support/test_util.h"

namespace grl {
namespace {

constexpr double kPi = 3.14159265358979323846;

// --- An independent implementation of the facts' equations -----------------------------------

using State3 = std::array<double, 3>;  // theta, omega, t

State3 derivative(const State3& x, double u) {
  const double J = 0.000191, m = 0.055, g = 9.81, l = 0.042, b = 0.000003, K = 0.0536, R = 9.5;
  return {x[1], (m * g * l * std::sin(x[0]) - b * x[1] - K * K / R * x[1] + K / R * u) / J, 1.0};
}

State3 axpy(const State3& x, double a, const State3& k) {
  return {x[0] + a * k[0], x[1] + a * k[1], x[2] + a * k[2]};
}

// `substeps` classic RK4 steps of size control_step / substeps with u held constant.
State3 rk4(State3 x, double u, double control_step = 0.03, int substeps = 5) {
  const double h = control_step / substeps;
  for (int s = 0; s < substeps; ++s) {
    const State3 k1 = derivative(x, u);
    const State3 k2 = derivative(axpy(x, h / 2, k1), u);
    const State3 k3 = derivative(axpy(x, h / 2, k2), u);
    const State3 k4 = derivative(axpy(x, h, k3), u);
    for (int i = 0; i < 3; ++i) x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  return x;
}

// Facts: alpha = fmod(|theta|, 2 pi), minus 2 pi above pi; r = -5 alpha^2 - 0.1 omega^2 - u^2.
double swingup_reward(double theta, double omega, double u) {
  double a = std::fmod(std::fabs(theta), 2 * kPi);
  if (a > kPi) a -= 2 * kPi;
  return -5 * a * a - 0.1 * omega * omega - u * u;
}

Vector vec(std::initializer_list<double> values) {
  Vector v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double d : values) v[i++] = d;
  return v;
}

std::string pendulum_yaml(const std::string& task) {
  return "environment:\n"
         "  type: environment/modeled\n"
         "  model:\n"
         "    type: model/dynamical\n"
         "    control_step: 0.03\n"
         "    integration_steps: 5\n"
         "    dynamics:\n"
         "      type: dynamics/pendulum\n"
         "  task:\n" +
         task;
}

const char* kSwingup = "    type: task/pendulum/swingup\n    timeout: 2.99\n";

// --- Dynamics ---------------------------------------------------------------------------------

TEST(PendulumDynamics, OneControlStepMatchesAnIndependentRk4) {
  auto tree = testing::build(pendulum_yaml(kSwingup));
  auto* model = tree->get<Model>("environment/model");
  ASSERT_NE(model, nullptr);
  struct Case {
    State3 x;
    double u;
  };
  for (const Case& c : {Case{{0.3, -1.2, 0.6}, 2.0}, Case{{kPi, 0, 0}, -3.0},
                        Case{{-2.0, 15.0, 1.5}, 0.7}, Case{{0.0, 0.0, 0.0}, 0.0}}) {
    Vector next;
    const double tau = model->step(vec({c.x[0], c.x[1], c.x[2]}), vec({c.u}), &next);
    const State3 expected = rk4(c.x, c.u);
    EXPECT_DOUBLE_EQ(tau, 0.03);
    ASSERT_EQ(next.size(), 3);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(next[i], expected[i], 1e-12 * (1 + std::fabs(expected[i])))
          << "component " << i << " from (" << c.x[0] << ", " << c.x[1] << ") u=" << c.u;
    }
  }
}

TEST(PendulumDynamics, UprightIsUnstableAndVoltageAcceleratesPositively) {
  auto tree = testing::build(pendulum_yaml(kSwingup));
  auto* dynamics = tree->get<Dynamics>("environment/model/dynamics");
  ASSERT_NE(dynamics, nullptr);
  Vector xd(3);
  // theta = 0 is upright: a small positive angle accelerates away from it.
  dynamics->eval(vec({0.01, 0, 0}), vec({0}), &xd);
  EXPECT_GT(xd[1], 0);
  EXPECT_DOUBLE_EQ(xd[2], 1.0);
  // At rest hanging down, omega_dot = (K/R) u / J (sin(pi) is ~1e-16).
  dynamics->eval(vec({kPi, 0, 0}), vec({3}), &xd);
  EXPECT_NEAR(xd[1], 0.0536 / 9.5 * 3 / 0.000191, 1e-9);
  EXPECT_DOUBLE_EQ(xd[0], 0.0);
  // Damping: viscous b plus back-EMF K^2/R, per unit omega.
  dynamics->eval(vec({kPi, 2.0, 0}), vec({0}), &xd);
  EXPECT_NEAR(xd[1], -(0.000003 + 0.0536 * 0.0536 / 9.5) * 2.0 / 0.000191, 1e-9);
  EXPECT_DOUBLE_EQ(xd[0], 2.0);
}

// Mirroring theta -> -theta (about upright, so also about hanging down) and the voltage gives the
// mirrored trajectory: the equations are odd in (theta, omega, u).
TEST(PendulumDynamics, MirroredStateAndVoltageGiveMirroredTrajectories) {
  auto tree = testing::build(pendulum_yaml(kSwingup));
  auto* model = tree->get<Model>("environment/model");
  ASSERT_NE(model, nullptr);
  Vector a = vec({2.5, -3.0, 0}), b = vec({-2.5, 3.0, 0}), na, nb;
  for (int k = 0; k < 200; ++k) {
    const double u = 3 * std::cos(0.15 * k);
    model->step(a, vec({u}), &na);
    model->step(b, vec({-u}), &nb);
    a = na;
    b = nb;
  }
  EXPECT_GT(std::fabs(a[0] - 2.5), 0.5);  // it moved
  EXPECT_NEAR(a[0], -b[0], 1e-9);
  EXPECT_NEAR(a[1], -b[1], 1e-7);
  EXPECT_EQ(a[2], b[2]);
}

// --- Swing-up task ----------------------------------------------------------------------------

TEST(PendulumSwingup, EnvironmentStepIntegratesFromTheHangingStart) {
  auto tree = testing::build(pendulum_yaml(kSwingup));
  auto* env = tree->get<Environment>("environment");
  Observation obs;
  env->start(0, &obs);
  ASSERT_EQ(obs.v.size(), 2);
  EXPECT_DOUBLE_EQ(obs.v[0], 0.0);  // hanging down: phi = (pi + pi) mod 2 pi = 0
  EXPECT_DOUBLE_EQ(obs.v[1], 0.0);
  State3 x = {kPi, 0, 0};
  const double voltages[] = {2.0, -1.0, 3.0, 0.5};
  for (double u : voltages) {
    double reward;
    int terminal;
    env->step(vec({u}), &obs, &reward, &terminal);
    x = rk4(x, u);
    double phi = std::fmod(x[0] + kPi, 2 * kPi);
    if (phi < 0) phi += 2 * kPi;
    EXPECT_NEAR(obs.v[0], phi, 1e-12);
    EXPECT_NEAR(obs.v[1], x[1], 1e-10);
    EXPECT_NEAR(reward, swingup_reward(x[0], x[1], u), 1e-9);
    EXPECT_EQ(terminal, kContinue);
    EXPECT_FALSE(obs.absorbing);
  }
}

TEST(PendulumSwingup, ObservationWrapsTheAngleSoThatUprightIsPi) {
  auto tree = testing::build(pendulum_yaml(kSwingup));
  auto* task = tree->get<Task>("environment/task");
  struct Case {
    double theta, phi;
  };
  const Case cases[] = {{0, kPi},
                        {kPi, 0},
                        {-kPi / 2, kPi / 2},
                        {kPi / 2, 3 * kPi / 2},
                        {3.5 * kPi, 0.5 * kPi},
                        {-3 * kPi + 0.25, 0.25},
                        {-kPi - 0.1, 2 * kPi - 0.1},
                        {2 * kPi + 1.0, kPi + 1.0}};
  for (const Case& c : cases) {
    Observation obs;
    int terminal;
    task->observe(vec({c.theta, 50.0, 1.0}), &obs, &terminal);
    EXPECT_NEAR(obs.v[0], c.phi, 1e-12) << "theta " << c.theta;
    EXPECT_GE(obs.v[0], 0.0);
    EXPECT_LT(obs.v[0], 2 * kPi);
    EXPECT_DOUBLE_EQ(obs.v[1], 50.0);  // omega is not clipped to the nominal 12 pi
  }
}

TEST(PendulumSwingup, RewardAtChosenStates) {
  auto tree = testing::build(pendulum_yaml(kSwingup));
  auto* task = tree->get<Task>("environment/task");
  const Vector s = vec({kPi, 0, 0});
  auto reward = [&](double theta, double omega, double u, double t_next = 0.03) {
    double r;
    task->evaluate(s, vec({u}), vec({theta, omega, t_next}), &r);
    return r;
  };
  EXPECT_NEAR(reward(0, 0, 0), 0.0, 1e-12);              // upright at rest: the best
  EXPECT_NEAR(reward(kPi, 0, 0), -5 * kPi * kPi, 1e-9);  // hanging down
  EXPECT_NEAR(reward(-kPi, 0, 0), -5 * kPi * kPi, 1e-9);
  EXPECT_NEAR(reward(0, 0, 2), -4.0, 1e-12);         // voltage costs u^2
  EXPECT_NEAR(reward(0, 3, 0), -0.9, 1e-12);         // 0.1 omega^2
  EXPECT_NEAR(reward(-2.5, 0, 0), -5 * 6.25, 1e-9);  // |theta| = 2.5 from upright
  EXPECT_NEAR(reward(4.0, 0, 0), -5 * std::pow(4.0 - 2 * kPi, 2), 1e-9);  // wraps past pi
  EXPECT_NEAR(reward(2 * kPi + 0.5, 1, -1), -5 * 0.25 - 0.1 - 1, 1e-9);
  // The reward is on the next state: the previous state does not matter.
  double r;
  task->evaluate(vec({0, 0, 0}), vec({0}), vec({kPi, 0, 0.03}), &r);
  EXPECT_NEAR(r, -5 * kPi * kPi, 1e-9);
  // A step of another length scales the reward by dt / 0.03.
  task->evaluate(vec({kPi, 0, 0}), vec({1}), vec({1.0, 2.0, 0.06}), &r);
  EXPECT_NEAR(r, 2 * (-5 - 0.4 - 1), 1e-9);
}

TEST(PendulumSwingup, ActionIsClippedToThreeVoltsButTheRewardUsesTheUnclippedAction) {
  auto tree = testing::build(pendulum_yaml(kSwingup));
  auto* env = tree->get<Environment>("environment");
  for (double u : {5.0, -7.5}) {
    Observation obs;
    env->start(0, &obs);
    double reward;
    int terminal;
    env->step(vec({u}), &obs, &reward, &terminal);
    const State3 clipped = rk4({kPi, 0, 0}, u > 0 ? 3.0 : -3.0);
    EXPECT_NEAR(obs.v[1], clipped[1], 1e-10) << "u " << u;
    EXPECT_NEAR(reward, swingup_reward(clipped[0], clipped[1], u), 1e-9) << "u " << u;
    EXPECT_LT(reward, swingup_reward(clipped[0], clipped[1], 3.0) - 10);
  }
  // Within range the action is applied as is.
  auto* task = tree->get<Task>("environment/task");
  Vector actuation;
  EXPECT_TRUE(task->actuate(vec({kPi, 0, 0}), vec({kPi, 0, 0}), vec({-2.25}), &actuation));
  EXPECT_DOUBLE_EQ(actuation[0], -2.25);
  task->actuate(vec({kPi, 0, 0}), vec({kPi, 0, 0}), vec({3.0001}), &actuation);
  EXPECT_DOUBLE_EQ(actuation[0], 3.0);
}

int episode_length(Environment* env, int test, int* last_terminal) {
  Observation obs;
  env->start(test, &obs);
  int terminal = kContinue, steps = 0;
  while (terminal == kContinue && steps < 10000) {
    double reward;
    env->step(vec({0.5}), &obs, &reward, &terminal);
    ++steps;
  }
  *last_terminal = terminal;
  return steps;
}

TEST(PendulumSwingup, AnEpisodeHasOneHundredControlStepsAtTimeout299) {
  auto tree = testing::build(pendulum_yaml(kSwingup));
  auto* env = tree->get<Environment>("environment");
  int terminal;
  EXPECT_EQ(episode_length(env, 0, &terminal), 100);
  EXPECT_EQ(terminal, kTimeout);
  EXPECT_EQ(episode_length(env, 1, &terminal), 100);
  // The timeout test is strict, on the state's time component.
  auto* task = tree->get<Task>("environment/task");
  Observation obs;
  task->observe(vec({0, 0, 2.99}), &obs, &terminal);
  EXPECT_EQ(terminal, kContinue);
  task->observe(vec({0, 0, 2.9900001}), &obs, &terminal);
  EXPECT_EQ(terminal, kTimeout);
  EXPECT_FALSE(obs.absorbing);
}

TEST(PendulumSwingup, StartStatesForLearningAndTestEpisodes) {
  // Without randomization every start is the hanging-down rest state.
  {
    auto tree = testing::build(pendulum_yaml(kSwingup));
    auto* task = tree->get<Task>("environment/task");
    for (int test : {0, 0, 1, 2}) {
      Vector s;
      task->start(test, &s);
      ASSERT_EQ(s.size(), 3);
      EXPECT_DOUBLE_EQ(s[0], kPi);
      EXPECT_DOUBLE_EQ(s[1], 0.0);
      EXPECT_DOUBLE_EQ(s[2], 0.0);
    }
  }
  // With randomization rho, learning starts at theta = pi + rho U(0,1) 2 pi; tests stay at pi.
  auto tree = testing::build(pendulum_yaml(std::string(kSwingup) + "    randomization: 0.5\n"));
  auto* env = tree->get<Environment>("environment");
  const int n = 2000;
  double sum = 0, lo = kInf, hi = -kInf;
  for (int k = 0; k < n; ++k) {
    Observation obs;
    env->start(0, &obs);
    const double phi = obs.v[0];  // = rho U 2 pi in [0, pi)
    EXPECT_DOUBLE_EQ(obs.v[1], 0.0);
    sum += phi;
    lo = std::min(lo, phi);
    hi = std::max(hi, phi);
    if (k % 100 == 0) {
      env->start(1 + k % 3, &obs);
      EXPECT_DOUBLE_EQ(obs.v[0], 0.0) << "test starts are not randomised";
    }
  }
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, kPi);
  EXPECT_LT(lo, 0.01 * kPi);
  EXPECT_GT(hi, 0.99 * kPi);
  // Mean of U(0, pi) is pi/2 with standard deviation pi / sqrt(12 n).
  EXPECT_NEAR(sum / n, kPi / 2, 5 * kPi / std::sqrt(12.0 * n));
}

TEST(PendulumSwingup, ProvidesTheFactsRanges) {
  auto tree = testing::build(pendulum_yaml(kSwingup));
  const Configuration& c = tree->find("environment/task")->configuration();
  EXPECT_EQ(c.get<int64_t>("observation_dims"), 2);
  EXPECT_EQ(c.get<int64_t>("action_dims"), 1);
  const Vector omin = c.get<Vector>("observation_min"), omax = c.get<Vector>("observation_max");
  ASSERT_EQ(omin.size(), 2);
  ASSERT_EQ(omax.size(), 2);
  EXPECT_DOUBLE_EQ(omin[0], 0.0);
  EXPECT_NEAR(omin[1], -12 * kPi, 1e-12);
  EXPECT_NEAR(omax[0], 2 * kPi, 1e-12);
  EXPECT_NEAR(omax[1], 12 * kPi, 1e-12);
  EXPECT_DOUBLE_EQ(c.get<Vector>("action_min")[0], -3.0);
  EXPECT_DOUBLE_EQ(c.get<Vector>("action_max")[0], 3.0);
  EXPECT_NEAR(c.get<double>("reward_min"), -5 * kPi * kPi - 0.1 * 144 * kPi * kPi - 9, 1e-9);
  EXPECT_DOUBLE_EQ(c.get<double>("reward_max"), 0.0);
  EXPECT_DOUBLE_EQ(c.get<double>("timeout"), 2.99);
  // And other objects can refer to them.
  auto ref = testing::build(pendulum_yaml(kSwingup) +
                            "d:\n  type: discretizer/uniform\n  min: environment/task/action_min\n"
                            "  max: environment/task/action_max\n  steps: [3]\n");
  EXPECT_DOUBLE_EQ(ref->find("d")->configuration().get<Vector>("min")[0], -3.0);
}

// --- Regulator task ---------------------------------------------------------------------------

const char* kRegulator = "    type: task/pendulum/regulator\n";

TEST(PendulumRegulator, AnEpisodeHas101StepsAtTimeout3) {
  auto tree = testing::build(pendulum_yaml(kRegulator));
  auto* env = tree->get<Environment>("environment");
  int terminal;
  EXPECT_EQ(episode_length(env, 1, &terminal), 101);
  EXPECT_EQ(terminal, kTimeout);
  EXPECT_DOUBLE_EQ(tree->find("environment/task")->configuration().get<double>("timeout"), 3.0);
}

TEST(PendulumRegulator, QuadraticRewardOnThePreviousStateAndRawObservation) {
  auto tree = testing::build(pendulum_yaml(kRegulator + std::string("    start: [0.1, 0]\n")));
  auto* env = tree->get<Environment>("environment");
  Observation obs;
  env->start(1, &obs);  // test 1: exactly the start state
  EXPECT_DOUBLE_EQ(obs.v[0], 0.1);
  EXPECT_DOUBLE_EQ(obs.v[1], 0.0);
  State3 x = {0.1, 0, 0};
  for (double u : {2.0, 5.0, -1.0}) {
    double reward;
    int terminal;
    env->step(vec({u}), &obs, &reward, &terminal);
    // r = -(1/2) q (theta - 0)^2 - (1/2) r u^2 with q = [1, 0], r = [0.01], on the state
    // *before* the step and the agent's (unclipped) action.
    EXPECT_NEAR(reward, -0.5 * x[0] * x[0] - 0.5 * 0.01 * u * u, 1e-12) << "u " << u;
    x = rk4(x, std::clamp(u, -3.0, 3.0));
    EXPECT_NEAR(obs.v[0], x[0], 1e-12);  // raw angle, not wrapped
    EXPECT_NEAR(obs.v[1], x[1], 1e-10);
  }
  const Configuration& c = tree->find("environment/task")->configuration();
  EXPECT_NEAR(c.get<Vector>("observation_min")[0], -kPi, 1e-12);
  EXPECT_NEAR(c.get<Vector>("observation_max")[1], 12 * kPi, 1e-12);
  EXPECT_DOUBLE_EQ(c.get<double>("reward_min"), -1000.0);
}

TEST(PendulumRegulator, StartStates) {
  auto tree = testing::build(pendulum_yaml(kRegulator + std::string("    stddev: [0.2, 0]\n")));
  auto* task = tree->get<Task>("environment/task");
  Vector s;
  task->start(1, &s);  // exactly `start`
  EXPECT_DOUBLE_EQ(s[0], kPi);
  EXPECT_DOUBLE_EQ(s[2], 0.0);
  // test > 1: a fixed pseudo-random start per test index.
  Vector a, b, c;
  task->start(2, &a);
  task->start(3, &b);
  task->start(2, &c);
  EXPECT_EQ(a, c);
  EXPECT_NE(a[0], b[0]);
  // Learning starts: N(start, stddev), different every time.
  const int n = 2000;
  double sum = 0, sum2 = 0;
  for (int k = 0; k < n; ++k) {
    task->start(0, &s);
    EXPECT_DOUBLE_EQ(s[1], 0.0);  // stddev 0 on omega
    sum += s[0] - kPi;
    sum2 += (s[0] - kPi) * (s[0] - kPi);
  }
  EXPECT_NEAR(sum / n, 0.0, 5 * 0.2 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.2, 0.2 * 5 / std::sqrt(2.0 * n));
}

// model/dynamical integrates the pendulum through the dynamics' own fixed-size RK4
// (Rk4Integrable); that must give exactly the states of the model's generic loop over
// Dynamics::eval, written out here with the same operations in the same order.
TEST(PendulumDynamics, FixedSizeIntegrationEqualsTheGenericLoopBitForBit) {
  auto tree = testing::build(pendulum_yaml(kSwingup));
  auto* model = tree->get<Model>("environment/model");
  auto* dynamics = tree->get<Dynamics>("environment/model/dynamics");
  ASSERT_NE(model, nullptr);
  ASSERT_NE(dynamics, nullptr);
  Rng rng(9);
  Vector x(3), u(1), next(3);
  x << kPi, 0, 0;
  for (int k = 0; k < 500; ++k) {
    u[0] = rng.uniform(-3, 3);
    model->step(x, u, &next);
    Vector r = x, k1(3), k2(3), k3(3), k4(3), t(3);
    const double h = 0.03 / 5;
    for (int s = 0; s < 5; ++s) {
      dynamics->eval(r, u, &k1);
      for (int i = 0; i < 3; ++i) k1[i] *= h, t[i] = r[i] + k1[i] / 2;
      dynamics->eval(t, u, &k2);
      for (int i = 0; i < 3; ++i) k2[i] *= h, t[i] = r[i] + k2[i] / 2;
      dynamics->eval(t, u, &k3);
      for (int i = 0; i < 3; ++i) k3[i] *= h, t[i] = r[i] + k3[i];
      dynamics->eval(t, u, &k4);
      for (int i = 0; i < 3; ++i) k4[i] *= h, r[i] += (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]) / 6;
    }
    for (int i = 0; i < 3; ++i) ASSERT_EQ(next[i], r[i]) << "element " << i << " step " << k;
    x = next;
    if (k % 100 == 99) x << rng.uniform(-4, 4), rng.uniform(-30, 30), 0;
  }
}

}  // namespace
}  // namespace grl
