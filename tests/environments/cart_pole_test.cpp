// Cart-pole: dynamics against the facts' equations, energy, symmetry, end stops and the tasks'
// rules (environment facts, section 2).
#include <cmath>

#include "environments/env_test_util.h"

namespace grl::testing {
namespace {

constexpr double kG = 9.8, kMc = 1.0, kMp = 0.1, kL = 0.5;

// Independent implementation of the facts' equations (5-D state with end stops).
std::vector<double> cart_pole(const std::vector<double>& s, double f) {
  const double M = kMc + kMp;
  const double th = s[1], w = s[3];
  const double temp = (f + kMp * kL * w * w * std::sin(th)) / M;
  const double thacc = (kG * std::sin(th) - std::cos(th) * temp) /
                       (kL * (4.0 / 3.0 - kMp * std::cos(th) * std::cos(th) / M));
  double xacc = temp - kMp * kL * thacc * std::cos(th) / M;
  double xd = s[2];
  if (s[0] > 2.4 && s[2] > 0) {
    xd = 0;
    if (xacc > 0) xacc = 0;
  }
  if (s[0] < -2.4 && s[2] < 0) {
    xd = 0;
    if (xacc < 0) xacc = 0;
  }
  return {xd, w, xacc, thacc, 1};
}

// Energy of the frictionless cart and rod (pole half-length l, inertia m l^2 / 3 about its
// centre), theta = 0 upright.
double energy(const Vector& s) {
  const double x_d = s[2], w = s[3], th = s[1];
  return 0.5 * (kMc + kMp) * x_d * x_d + kMp * kL * x_d * w * std::cos(th) +
         0.5 * (4.0 / 3.0) * kMp * kL * kL * w * w + kMp * kG * kL * std::cos(th);
}

const char* kSwingup = "    type: task/cart_pole/swingup\n";

TEST(CartPoleDynamics, DerivativeMatchesEquationsAtAChosenState) {
  auto tree = build(modeled(dynamical("dynamics/cart_pole"), kSwingup));
  const auto* dyn = tree->get<Dynamics>("environment/model/dynamics");
  ASSERT_NE(dyn, nullptr);
  const Vector s = constant({0.3, 0.4, -0.5, 1.2, 0.7});
  const Vector xd = derivative(*dyn, s, constant({2.0}));
  // By hand: temp = (2 + 0.05 * 1.44 * sin 0.4) / 1.1.
  const double temp = (2 + 0.05 * 1.44 * std::sin(0.4)) / 1.1;
  const double thacc = (9.8 * std::sin(0.4) - std::cos(0.4) * temp) /
                       (0.5 * (4.0 / 3 - 0.1 * std::pow(std::cos(0.4), 2) / 1.1));
  EXPECT_NEAR(xd[0], -0.5, 1e-15);
  EXPECT_NEAR(xd[1], 1.2, 1e-15);
  EXPECT_NEAR(xd[3], thacc, 1e-12);
  EXPECT_NEAR(xd[2], temp - 0.05 * thacc * std::cos(0.4) / 1.1, 1e-12);
  EXPECT_EQ(xd[4], 1);
  // The centripetal term uses omega, not theta (the reference's defect).
  const Vector s2 = constant({0, 0.4, 0, 3.0, 0});
  const std::vector<double> want = cart_pole(to_std(s2), 0);
  EXPECT_NEAR(derivative(*dyn, s2, constant({0}))[3], want[3], 1e-12);
}

TEST(CartPoleDynamics, ControlStepIsFiveRk4StepsOfTheEquations) {
  auto tree = build(modeled(dynamical("dynamics/cart_pole"), kSwingup));
  auto* model = tree->get<Model>("environment/model");
  Vector s = constant({0.1, 2.0, 0.3, -1.0, 0}), next;
  std::vector<double> ref = to_std(s);
  for (int k = 0; k < 20; ++k) {
    EXPECT_DOUBLE_EQ(model->step(s, constant({5.0}), &next), 0.05);
    for (int i = 0; i < 5; ++i)
      ref = rk4_step([](const std::vector<double>& x) { return cart_pole(x, 5.0); }, ref, 0.01);
    s = next;
  }
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(s[i], ref[i], 1e-10) << i;
}

TEST(CartPoleDynamics, EnergyIsConservedWithoutForce) {
  auto tree = build(modeled(dynamical("dynamics/cart_pole"), kSwingup));
  auto* model = tree->get<Model>("environment/model");
  Vector s = constant({0, M_PI / 2, 0, 0, 0}), next;
  const double e0 = energy(s);
  double max_x = 0;
  for (int k = 0; k < 200; ++k) {  // 10 s
    model->step(s, constant({0}), &next);
    s = next;
    max_x = std::max(max_x, std::fabs(s[0]));
  }
  EXPECT_NEAR(s[4], 10, 1e-9);
  EXPECT_LT(max_x, 2.4);  // the end stops were never touched
  EXPECT_NEAR(energy(s), e0, 1e-5 * std::fabs(e0) + 1e-7);
}

TEST(CartPoleDynamics, MirroredStateAndForceGiveMirroredTrajectories) {
  auto tree = build(modeled(dynamical("dynamics/cart_pole"), kSwingup));
  auto* model = tree->get<Model>("environment/model");
  Vector a = constant({0.2, 0.3, 0.5, -0.7, 0}), b = a, na, nb;
  b.head(4) = -b.head(4);
  for (int k = 0; k < 60; ++k) {
    const double f = 10 * std::sin(0.3 * k);
    model->step(a, constant({f}), &na);
    model->step(b, constant({-f}), &nb);
    a = na;
    b = nb;
  }
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(a[i], -b[i], 1e-9) << i;
}

TEST(CartPoleDynamics, EndStopHoldsThePositionAndOnlyBlocksOutwardMotion) {
  auto tree = build(modeled(dynamical("dynamics/cart_pole"), kSwingup));
  const auto* dyn = tree->get<Dynamics>("environment/model/dynamics");
  const Vector out = derivative(*dyn, constant({2.5, 0, 1.0, 0, 0}), constant({10}));
  EXPECT_EQ(out[0], 0);
  EXPECT_EQ(out[2], 0);
  const Vector in = derivative(*dyn, constant({2.5, 0, -1.0, 0, 0}), constant({10}));
  EXPECT_EQ(in[0], -1.0);
  EXPECT_GT(in[2], 0);  // not moving outward: nothing is blocked
  const Vector pull = derivative(*dyn, constant({2.5, 0, 1.0, 0, 0}), constant({-10}));
  EXPECT_EQ(pull[0], 0);
  EXPECT_LT(pull[2], 0);  // inward acceleration passes
}

TEST(CartPoleSwingup, ConstantPushFromRestReachesTheEndStopAfter66Steps) {
  auto tree = build(modeled(dynamical("dynamics/cart_pole"), kSwingup));
  auto* env = tree->get<Environment>("environment");
  EpisodeResult r = run_episode(env, 1, [](const Observation&) { return constant({0.5}); });
  EXPECT_EQ(r.steps, 66);
  EXPECT_EQ(r.terminal, kAbsorbing);
  EXPECT_TRUE(r.last.absorbing);
  EXPECT_GT(std::fabs(r.last.v[0]), 2.4);
}

TEST(CartPoleSwingup, ObservationRewardAndTermination) {
  auto tree = build(modeled(dynamical("dynamics/cart_pole"), kSwingup));
  auto* task = tree->get<Task>("environment/task");
  Observation obs;
  int terminal;
  Vector s;
  task->start(1, &s);
  EXPECT_EQ(s.size(), 5);
  EXPECT_DOUBLE_EQ(s[1], M_PI);  // randomization 0: hanging down, in test and learning episodes
  task->start(0, &s);
  EXPECT_DOUBLE_EQ(s[1], M_PI);
  task->observe(constant({0, 0, 0, 0, 0}), &obs, &terminal);
  EXPECT_NEAR(obs.v[1], M_PI, 1e-15);  // upright observed as pi
  EXPECT_EQ(terminal, kContinue);
  task->observe(constant({2.4, 0, 0, 0, 9.99}), &obs, &terminal);
  EXPECT_EQ(terminal, kContinue);  // both limits are strict
  task->observe(constant({2.4000001, 0, 0, 0, 0}), &obs, &terminal);
  EXPECT_EQ(terminal, kAbsorbing);
  task->observe(constant({0, 0, 0, 0, 9.9900001}), &obs, &terminal);
  EXPECT_EQ(terminal, kTimeout);
  double r;
  const Vector next = constant({1, M_PI + 0.5, 2, 3, 0.05});
  task->evaluate(constant({0, M_PI, 0, 0, 0}), constant({15}), next, &r);
  // potential(next) = -2 x^2 - 0.1 xd^2 - alpha^2 - 0.1 w^2 with alpha = pi - 0.5 from upright.
  const double alpha = M_PI - 0.5;
  EXPECT_NEAR(r, -2 - 0.4 - alpha * alpha - 0.9, 1e-12);
  task->evaluate(constant({0, 0, 0, 0, 0}), constant({0}), constant({-2.5, 0, 0, 0, 0.05}), &r);
  EXPECT_NEAR(r, -2 * 6.25 - 10000, 1e-9);
}

TEST(CartPoleSwingup, ProvidedRanges) {
  auto tree = build(modeled(dynamical("dynamics/cart_pole"), kSwingup));
  EXPECT_TRUE(provided(*tree, "environment/task/observation_min")
                  .isApprox(constant({-2.4, 0, -10, -5 * M_PI})));
  EXPECT_TRUE(provided(*tree, "environment/task/observation_max")
                  .isApprox(constant({2.4, 2 * M_PI, 10, 5 * M_PI})));
  EXPECT_EQ(provided(*tree, "environment/task/action_min")[0], -15);
  EXPECT_EQ(provided(*tree, "environment/task/action_max")[0], 15);
  EXPECT_EQ(provided(*tree, "environment/task/observation_dims")[0], 4);
}

TEST(CartPoleSwingup, NonFailingEpisodeHas200Steps) {
  auto tree = build(modeled(dynamical("dynamics/cart_pole"), kSwingup));
  EpisodeResult r = run_episode(tree->get<Environment>("environment"), 1,
                                [](const Observation&) { return constant({0}); });
  EXPECT_EQ(r.steps, 200);
  EXPECT_EQ(r.terminal, kTimeout);
}

TEST(CartPoleBalancing, StartRewardAndFailure) {
  auto tree =
      build(modeled(dynamical("dynamics/cart_pole"), "    type: task/cart_pole/balancing\n"), 7);
  auto* task = tree->get<Task>("environment/task");
  Vector s;
  for (int test : {0, 1, 2}) {
    for (int k = 0; k < 50; ++k) {
      task->start(test, &s);
      EXPECT_EQ(s[0], 0);
      EXPECT_LE(std::fabs(s[1]), 0.05);
      EXPECT_EQ(s[2], 0);
      EXPECT_EQ(s[4], 0);
    }
  }
  const double limit = 12 * M_PI / 180;
  Observation obs;
  int terminal;
  task->observe(constant({0, limit, 0, 0, 0}), &obs, &terminal);
  EXPECT_EQ(terminal, kContinue);
  task->observe(constant({0, limit + 1e-9, 0, 0, 0}), &obs, &terminal);
  EXPECT_EQ(terminal, kAbsorbing);
  task->observe(constant({-2.41, 0, 0, 0, 0}), &obs, &terminal);
  EXPECT_EQ(terminal, kAbsorbing);
  double r;
  // Reward on the previous state: 1 - (|x| + |theta|) / (2.4 + 12 deg).
  task->evaluate(constant({1.0, -0.1, 0, 0, 0}), constant({0}), constant({0, 0, 0, 0, 0.05}), &r);
  EXPECT_NEAR(r, 1 - 1.1 / (2.4 + limit), 1e-12);
  task->evaluate(constant({0, 0, 0, 0, 0}), constant({0}), constant({0, 0.3, 0, 0, 0.05}), &r);
  EXPECT_EQ(r, 0);
  EpisodeResult e = run_episode(tree->get<Environment>("environment"), 1, [](const Observation& o) {
    return constant({o.v[1] > 0 ? 15.0 : -15.0});
  });
  EXPECT_GT(e.steps, 0);
}

TEST(CartPoleRegulator, ConstantForceFromTiltedStartGivesTheReferenceReturn) {
  auto tree = build(modeled(dynamical("dynamics/cart_pole"),
                            "    type: task/cart_pole/regulator\n    start: [0, 0.1, 0, 0]\n"
                            "    q: [1, 1, 0, 0]\n    r: [0.01]\n"));
  EpisodeResult r = run_episode(tree->get<Environment>("environment"), 1,
                                [](const Observation&) { return constant({0.5}); });
  EXPECT_EQ(r.steps, 200);
  EXPECT_NEAR(r.reward, -2119.640, 5e-4);
}

TEST(CartPoleRegulator, Defaults) {
  auto tree =
      build(modeled(dynamical("dynamics/cart_pole"), "    type: task/cart_pole/regulator\n"));
  const Configuration& c = tree->get<Task>("environment/task")->configuration();
  EXPECT_TRUE(c.get<Vector>("stddev").isApprox(constant({0.1, 0.1, 0, 0})));
  EXPECT_TRUE(c.get<Vector>("q").isApprox(constant({1, 1, 0, 0})));
  EXPECT_DOUBLE_EQ(c.get<double>("timeout"), 9.99);
  EXPECT_TRUE(provided(*tree, "environment/task/observation_max")
                  .isApprox(constant({2.4, M_PI, 10, 5 * M_PI})));
  EXPECT_NE(build_error(modeled(
                dynamical("dynamics/cart_pole"),
                "    type: task/cart_pole/regulator\n    start: [0, 0]\n    stddev: [0, 0]\n"
                "    q: [1, 1]\n    goal: [0, 0]\n")),
            "");
}

}  // namespace
}  // namespace grl::testing
