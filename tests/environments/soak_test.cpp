// Random-policy soak: 1,000 episodes per task, with uniformly random actions in the task's
// action range, stay finite and inside each task's documented bounds (docs/environments.md):
// the observations against the provided bounds (with the documented allowances) and the model
// state (environment/modeled's `state` signal, read after every step) against the bounds of
// each system. Where a state element is not confined by the system (velocities, unwrapped
// angles, positions of free bodies) the bound is derived from the dynamics in the comment next
// to it; most of these use the input-power argument below. The Lua task is soaked too, and so
// are the two bundled environment/ode scenes, each in a test of its own (see ode_soak());
// environment/ode keeps its state inside the ODE world and its observations are the scene's
// state variables (body positions and rates), so for it the state bounds are checked on the
// observation.
#include <cmath>
#include <iostream>

#include "environments/env_test_util.h"
#include "grl/core/configurable.h"
#include "grl/core/rng.h"
#include "grl/signals/signal.h"

namespace grl::testing {
namespace {

// Lower and upper bound of one state element.
struct Range {
  double lo, hi;
};
Range sym(double b) { return {-b, b}; }
Range between(double lo, double hi) { return {lo, hi}; }

// Input-power bound on the speeds of a mechanical system driven by a force (or torque) |F| <= f
// acting on a coordinate whose body has mass (inertia) m: the kinetic energy is at least that
// body's own 1/2 m v^2, so the power F v <= f sqrt(2 E / m) and d sqrt(E)/dt <= f / sqrt(2 m);
// friction and the end stops (which only remove outward acceleration) do not add energy. With
// E0 the initial energy above the potential minimum (kinetic + potential range), after T
// seconds E <= (sqrt(E0) + f T / sqrt(2 m))^2, and every body i with mass (or central inertia)
// m_i moves no faster than sqrt(2 E / m_i).
double energy_bound(double e0, double f, double m, double T) {
  const double r = std::sqrt(e0) + f * T / std::sqrt(2 * m);
  return r * r;
}
double speed_bound(double energy, double m_i) { return std::sqrt(2 * energy / m_i); }

struct Soak {
  const char* name;
  std::string yaml;
  int max_steps;  // per episode (episodes end earlier on termination)
  // Allowed excess over the provided observation bounds, per observation element (empty = none);
  // see docs/environments.md for why some observations may exceed their nominal range.
  std::vector<double> slack;
  // Bounds of every model state element (including the time). For environment/ode: of every
  // observation element (its state variables).
  std::vector<Range> state;
  int episodes = 1000;
  const char* requires_type = nullptr;  // add-on type that must be registered (else skipped)
};

std::string dyn(const std::string& dynamics, const std::string& task, double step = 0.05,
                int sub = 5, const std::string& extra = "") {
  return modeled(dynamical(dynamics, step, sub) + extra, "    type: " + task + "\n");
}

const char* kMap = "map:\n  type: mapping/puddle\n  seed: 3\n  smoothing: 0.08\n  steepness: 2\n";

// Time element: from 0 to the longest soak episode (max_steps control steps of dt).
Range clock_range(int steps, double dt) { return {0, steps * dt + 1e-9}; }

// Pendulum (facts 1): |d omega/dt| has the sign of -omega once the damping (b + K^2/R) |omega|
// exceeds the largest motor torque (K/R) 3 V plus the largest gravity torque m g l, so
// |omega| <= ((K/R) 3 + m g l) / (b + K^2/R) = 129.6 rad/s (starting from rest). The angle is
// not wrapped in the state: |theta| <= |theta0| + omega_max T, with theta0 = pi (regulator:
// N(pi, 0.1), within pi + 1).
std::vector<Range> pendulum_state(int steps, double dt = 0.03) {
  const double omega_max = (0.0536 / 9.5 * 3 + 0.055 * 9.81 * 0.042) / (0.000003 + 0.0536 * 0.0536 / 9.5);
  return {sym(M_PI + 1 + omega_max * steps * dt), sym(omega_max), clock_range(steps, dt)};
}

// Cart-pole (facts 2): the end stops keep |x| within 2.4 plus one control step of motion (the
// observation allowance, 0.5); cart 1 kg, pole 0.1 kg of length 1 m (central inertia 0.1/12),
// force <= 15 N, potential range 2 m g l = 0.98 J, start at rest: input-power bound.
std::vector<Range> cart_pole_state(int steps) {
  const double T = steps * 0.05, e = energy_bound(0.98, 15, 1, T);
  const double omega = speed_bound(e, 0.1 / 12);
  return {sym(2.9), sym(M_PI + 1 + omega * T), sym(speed_bound(e, 1)), sym(omega), clock_range(steps, 0.05)};
}

// Cart-double-pole (facts 3): cart 0.5 kg, poles 0.5 kg of 0.6 m (central inertia 0.015),
// force <= 20 N, potential range 2 g (m lc1 + m L1 + m lc2) = 11.8 J, start at rest.
std::vector<Range> cart_double_pole_state(int steps) {
  const double T = steps * 0.05, e = energy_bound(2 * 9.82 * 0.6, 20, 0.5, T);
  const double omega = speed_bound(e, 0.015), angle = M_PI + 1 + omega * T;
  return {sym(2.9),   sym(angle), sym(angle), sym(speed_bound(e, 0.5)),
          sym(omega), sym(omega), clock_range(steps, 0.05)};
}

// Acrobot (facts 4): accelerations beyond |theta1'| > 4 pi, |theta2'| > 9 pi that push further
// out are cut, so the rates overshoot by less than one sub-step (0.5 rad/s allowed); the angles
// are not wrapped: |theta| <= pi + 1 + rate_max T.
std::vector<Range> acrobot_state(int steps) {
  const double T = steps * 0.05, w1 = 4 * M_PI + 0.5, w2 = 9 * M_PI + 0.5;
  return {sym(M_PI + 1 + w1 * T), sym(1 + w2 * T), sym(w1), sym(w2), clock_range(steps, 0.05)};
}

// Two-link manipulator (facts 12): rates cut at 2 pi (0.5 rad/s overshoot allowed); unwrapped
// angles from starts within pi + 5 pi (balancing: U(0, 2 pi); regulator: N(pi, pi/2)).
std::vector<Range> tlm_state(int steps) {
  const double T = steps * 0.05, w = 2 * M_PI + 0.5;
  return {sym(6 * M_PI + w * T), sym(6 * M_PI + w * T), sym(w), sym(w), clock_range(steps, 0.05)};
}

// Mountain world and puddle world: [x, y, x', y', t] on the unit square.
// Mountain (facts 5): per axis x'' = (u/m - g sin a) cos a - g mu x' cos a - k d with cos a > 0,
// so friction only slows, the spring (compression d past a wall) is conservative, and the rest
// is a force of at most |u| + g = 2 on the unit mass: E = 1/2 x'^2 + 1/2 k d^2 obeys the
// input-power bound from rest: |x'| <= sqrt(2E), d <= sqrt(2E / k) (k = 1000).
std::vector<Range> mountain_state(int steps) {
  const double T = steps * 0.05, e = energy_bound(0, 2, 1, T);
  const double v = speed_bound(e, 1), d = speed_bound(e, 1000);
  return {between(-d, 1 + d), between(-d, 1 + d), sym(v), sym(v), clock_range(steps, 0.05)};
}
// Puddle (facts 6): x' <- (x' + 0.01 u) rho with rho <= 1 and |u| <= 1, and a wall reverses at
// half speed, so |x'| <= 0.01 per sub-step from rest: 5 sub-steps per control step; positions
// pass a wall by at most one sub-step of motion.
std::vector<Range> puddle_state(int steps) {
  const double v = 0.01 * 5 * steps, d = 0.01 * v;
  return {between(-d, 1 + d), between(-d, 1 + d), sym(v), sym(v), clock_range(steps, 0.05)};
}
// Pinball (facts 8): the speed grows by at most |a| h <= sqrt(2) h per sub-step and a
// reflection rotates the velocity and scales it by the restitution 0.5; the ball passes a wall
// by less than its radius plus one sub-step (the observation allowance, 0.02).
std::vector<Range> pinball_state(int steps) {
  const double v = std::sqrt(2.0) * 0.05 * steps;
  return {between(-0.02, 1.02), between(-0.02, 1.02), sym(v), sym(v), clock_range(steps, 0.05)};
}

// Compass walker (facts 9), T = steps * 0.2 s: theta and phi are wrapped into [-pi, pi);
// |theta''| = |sin(theta - gamma)| <= 1 and a heel strike multiplies theta' by cos 2 theta, so
// |theta'| <= 0.19 (start) + T; |phi''| <= theta'^2 + 2 + |u| and a strike sets phi' to at most
// 2 |theta'|; the hip (unit legs) moves at |theta'| at most and each foot is within 1 of it, so
// the feet and the hip stay within 2 + theta'_max T of the start (foot at 0); a step (the foot
// displacement at a strike) is at most 2 legs long; the timeout element is T or 2T (test).
std::vector<Range> walker_state(int steps, double u_max, double timeout = 100) {
  const double T = steps * 0.2, w = 0.1561 * 1.2 + T;
  const double phid = 2 * w + (w * w + 2 + u_max) * T, x = 2 + w * T;
  return {sym(M_PI),     sym(M_PI), sym(w),    sym(phid),       between(0, 1),
          sym(x),        sym(x),    sym(w),    between(-2, 2), clock_range(steps, 0.2),
          between(timeout, 2 * timeout)};
}

// Flyer2d (facts 10): thrust 1 + u1 + u2 in [0, 2] N on 0.1 kg, so |x''| <= 20, |y''| <= 20 + g;
// |theta''| <= |u2 - u1| l / I = 300 rad/s^2; start at rest, positions N(0, 0.1); the walls at 1
// stop outward motion (past them by one sub-step of motion at most).
std::vector<Range> flyer_state(int steps) {
  const double T = steps * 0.05, vx = 20 * T, vy = (20 + 9.81) * T, w = 300 * T;
  return {sym(1 + 0.01 * vx), sym(1 + 0.01 * vy), sym(1 + w * T), sym(vx), sym(vy), sym(w),
          clock_range(steps, 0.05)};
}

// Swimmer (facts 11), 3 unit segments (central inertia 1/12, total mass 3), 2 joint torques of
// at most 5: the power sum tau_j (w_{j+1} - w_j) <= 20 w_max with w_max <= sqrt(2 E / (1/12)),
// which is the input-power bound with f = 20 on m = 1/12; the fluid only dissipates. Start: CoM
// speed below sqrt(2) 0.1 pi (E0 < 0.3), angles within 0.1 pi, CoM 15 m from the target.
std::vector<Range> swimmer_state(int steps) {
  const double T = steps * 0.05, e = energy_bound(0.3, 20, 1.0 / 12, T);
  const double w = speed_bound(e, 1.0 / 12), v = speed_bound(e, 3), a = 0.1 * M_PI + w * T;
  return {sym(15 + v * T), sym(15 + v * T), sym(a), sym(a), sym(a), sym(v), sym(v), sym(w),
          sym(w), sym(w), clock_range(steps, 0.05)};
}

std::vector<Soak> soaks() {
  const double inf = kInf;
  const std::string lua_task =
      "    type: task/lua\n    file: " + source_path("cfg/lua/pendulum_swingup.lua") +
      "\n    options: \"timeout = 2.99; randomization = 0\"\n";
  return {
      {"pendulum/swingup", dyn("dynamics/pendulum", "task/pendulum/swingup", 0.03), 100, {},
       pendulum_state(100)},
      {"pendulum/regulator",
       dyn("dynamics/pendulum", "task/pendulum/regulator", 0.03),
       101,
       {inf, 0},
       pendulum_state(101)},
      {"cart_pole/swingup",
       dyn("dynamics/cart_pole", "task/cart_pole/swingup"),
       200,
       {0.5, 0, 0, 0},
       cart_pole_state(200)},
      {"cart_pole/balancing",
       dyn("dynamics/cart_pole", "task/cart_pole/balancing"),
       200,
       {0.5, 0.3, inf, inf},
       cart_pole_state(200)},
      {"cart_pole/regulator",
       dyn("dynamics/cart_pole", "task/cart_pole/regulator"),
       200,
       {0.5, inf, inf, inf},
       cart_pole_state(200)},
      {"cart_double_pole/balancing",
       dyn("dynamics/cart_double_pole", "task/cart_double_pole/balancing"),
       200,
       {0.5, 0.5, 0.5, inf, inf, inf},
       cart_double_pole_state(200)},
      {"cart_double_pole/swingup",
       dyn("dynamics/cart_double_pole", "task/cart_double_pole/swingup"),
       100,
       {0.5, 0, 0, 0, inf, inf},
       cart_double_pole_state(100)},
      {"cart_double_pole/regulator",
       dyn("dynamics/cart_double_pole", "task/cart_double_pole/regulator"),
       100,
       {0.5, inf, inf, inf, inf, inf},
       cart_double_pole_state(100)},
      {"acrobot/balancing",
       dyn("dynamics/acrobot", "task/acrobot/balancing"),
       100,
       {0.1, 0.1, inf, inf},
       acrobot_state(100)},
      {"acrobot/regulator",
       dyn("dynamics/acrobot", "task/acrobot/regulator"),
       100,
       {0, 0, 0.5, 0.5},
       acrobot_state(100)},
      {"mountain/regulator",
       std::string(kMap) + modeled(dynamical("dynamics/mountain") + "      map: map\n",
                                   "    type: task/mountain/regulator\n    stddev: [0, 0, 0, 0]\n"),
       100,
       {0.3, 0.3, inf, inf},
       mountain_state(100)},
      {"puddle/regulator",
       std::string(kMap) +
           modeled("    type: model/puddle\n    map: map\n",
                   "    type: task/puddle/regulator\n    map: map\n    stddev: [0, 0, 0, 0]\n"),
       100,
       {0.05, 0.05, inf, inf},
       puddle_state(100)},
      // Grid cells only; the time element is not advanced.
      {"windy/movement",
       modeled("    type: model/windy\n", "    type: task/windy/movement\n"),
       100,
       {},
       {between(0, 9), between(0, 6), between(0, 0)}},
      {"pinball/movement",
       modeled("    type: model/pinball\n", "    type: task/pinball/movement\n"),
       100,
       {0.02, 0.02, inf, inf},
       pinball_state(100)},
      {"pinball/regulator",
       modeled("    type: model/pinball\n", "    type: task/pinball/regulator\n"),
       100,
       {0.02, 0.02, inf, inf},
       pinball_state(100)},
      {"compass_walker/walk",
       modeled("    type: model/compass_walker\n", "    type: task/compass_walker/walk\n"),
       50,
       {0.2, 0.4, 0, 0, 0.5, 0, 0},
       walker_state(50, 1.2)},
      {"compass_walker/vref",
       modeled("    type: model/compass_walker\n", "    type: task/compass_walker/vref\n"),
       50,
       {0.5, 1.5, inf, inf, 0.5},
       walker_state(50, 10)},
      {"compass_walker/vrefu",
       modeled("    type: model/compass_walker\n", "    type: task/compass_walker/vrefu\n"),
       50,
       {0.5, 1.5, inf, inf, 0.5},
       walker_state(50, 10)},
      {"flyer2d/regulator",
       dyn("dynamics/flyer2d", "task/flyer2d/regulator"),
       60,
       {0.1, 0.1, 0, inf, inf, inf},
       flyer_state(60)},
      {"swimmer/reaching",
       "environment:\n  type: environment/modeled\n  model:\n    type: model/dynamical\n    "
       "dynamics:\n"
       "      type: dynamics/swimmer\n      segments: 3\n  task:\n    type: task/swimmer/reaching\n"
       "    segments: 3\n    randomization: 0.1\n",
       20,
       {0, 0, 0, 0, 0, 0, inf, inf, inf},
       swimmer_state(20)},
      {"tlm/balancing", dyn("dynamics/tlm", "task/tlm/balancing"), 61, {0, 0, 0.5, 0.5},
       tlm_state(61)},
      {"tlm/regulator", dyn("dynamics/tlm", "task/tlm/regulator"), 50, {0, 0, 0.5, 0.5},
       tlm_state(50)},
      {"tlm/reaching", dyn("dynamics/tlm", "task/tlm/reaching"), 50, {0, 0, 0.5, 0.5, 0, 0},
       tlm_state(50)},
      // cfg/lua/pendulum_swingup.lua on dynamics/pendulum (the pendulum swing-up in Lua).
      {"lua/pendulum_swingup",
       modeled(dynamical("dynamics/pendulum", 0.03), lua_task),
       100,
       {},
       pendulum_state(100),
       1000,
       "task/lua"},
  };
}

// The bundled environment/ode scenes (addons/ode/scenes), 1,000 episodes each like every other
// task. Each soaks in a test of its own, so that ctest -j runs them next to the others: a control
// step is 120 (pendulum) or 50 (cart-pole) ODE steps of about 8,000 (one body, one hinge) or
// 16,000 (two bodies, two joints) instructions, nearly all inside dWorldStep. The work per
// episode is constant (callgrind: 100.8 million instructions per pendulum episode for episodes
// 1-10, 391-400 and 791-800 alike, docs/ode.md), so the soak takes about 25 s (pendulum, 101
// control steps per episode) and 9 s (cart-pole: random forces push the cart past the rail end
// after about 57 steps) in the release build, against 4 s for all the other soaks together.
Soak ode_soak(const std::string& scene) {
  const std::string yaml = "environment:\n  type: environment/ode\n  xml: " +
                           source_path("addons/ode/scenes/" + scene) + "\n  randomize: 1\n";
  if (scene == "pendulum.xml") {
    // Observation [phi, omega] with phi in [0, 2 pi]; the same motor and pendulum constants as
    // dynamics/pendulum, so the same rate bound.
    return {"ode/pendulum", yaml, 100, {}, {between(0, 2 * M_PI), sym(pendulum_state(100)[1].hi)},
            1000, "environment/ode"};
  }
  // Cart-pole: observation [x, phi, x', omega] (phi in [0, 2 pi]); the same masses, force and
  // potential as dynamics/cart_pole, the episode ends past the rail end (|x| > 2.4).
  const double e = energy_bound(0.98, 15, 1, 10);
  return {"ode/cart_pole", yaml, 200, {0.5, 0, kInf, kInf},
          {sym(2.9), between(0, 2 * M_PI), sym(speed_bound(e, 1)), sym(speed_bound(e, 0.1 / 12))},
          1000, "environment/ode"};
}

void run_soak(const Soak& soak) {
  {
    SCOPED_TRACE(soak.name);
    if (soak.requires_type && Registry::instance().find(soak.requires_type) == nullptr) {
      std::cout << "[  SKIPPED ] soak of " << soak.name << ": " << soak.requires_type
                << " is not built\n";
      return;
    }
    auto tree = build(soak.yaml, 42);
    auto* env = tree->get<Environment>("environment");
    ASSERT_NE(env, nullptr);
    const bool ode = std::string(soak.requires_type ? soak.requires_type : "") == "environment/ode";
    const std::string prefix = ode ? "environment/" : "environment/task/";
    const Vector omin = provided(*tree, prefix + "observation_min");
    const Vector omax = provided(*tree, prefix + "observation_max");
    const Vector amin = provided(*tree, prefix + "action_min");
    const Vector amax = provided(*tree, prefix + "action_max");
    // The model state, published by environment/modeled after every step.
    const VectorSignal* state_signal = ode ? nullptr : tree->get<VectorSignal>("environment/state");
    ASSERT_TRUE(ode || state_signal != nullptr);
    const Eigen::Index n = omin.size(), ns = static_cast<Eigen::Index>(soak.state.size());
    Vector slack = Vector::Zero(n);
    for (size_t i = 0; i < soak.slack.size() && i < size_t(n); ++i)
      slack[Eigen::Index(i)] = soak.slack[i];
    Rng rng(7);
    Vector action(amin.size()), state;
    Vector worst = Vector::Zero(n), worst_state = Vector::Constant(ns, -kInf);
    Vector state_at_worst = Vector::Zero(ns);
    long steps = 0;
    bool finite = true, state_finite = true;
    for (int episode = 0; episode < soak.episodes; ++episode) {
      Observation obs;
      env->start(episode % 10 == 9 ? 1 : 0, &obs);
      int terminal = kContinue;
      for (int k = 0; k < soak.max_steps && terminal == kContinue; ++k) {
        for (Eigen::Index i = 0; i < action.size(); ++i) action[i] = rng.uniform(amin[i], amax[i]);
        double reward = 0;
        env->step(action, &obs, &reward, &terminal);
        ++steps;
        finite = finite && obs.v.allFinite() && std::isfinite(reward);
        ASSERT_EQ(obs.v.size(), n);
        for (Eigen::Index i = 0; i < n; ++i) {
          worst[i] = std::max(worst[i], std::max(omin[i] - obs.v[i], obs.v[i] - omax[i]));
        }
        if (ode) {
          state = obs.v;
        } else {
          state_signal->get(&state);
        }
        ASSERT_EQ(state.size(), ns) << "state elements";
        state_finite = state_finite && state.allFinite();
        for (Eigen::Index i = 0; i < ns; ++i) {
          const Range& r = soak.state[size_t(i)];
          // How far outside [lo, hi] (<= 0 inside).
          const double excess = std::max(r.lo - state[i], state[i] - r.hi);
          if (excess > worst_state[i]) {
            worst_state[i] = excess;
            state_at_worst[i] = state[i];
          }
        }
      }
    }
    EXPECT_TRUE(finite);
    EXPECT_TRUE(state_finite);
    EXPECT_GE(steps, soak.episodes);  // every episode takes at least one step
    for (Eigen::Index i = 0; i < n; ++i) {
      EXPECT_LE(worst[i], slack[i])
          << "observation element " << i << " exceeds its bounds by " << worst[i];
    }
    for (Eigen::Index i = 0; i < ns; ++i) {
      const Range& r = soak.state[size_t(i)];
      EXPECT_LE(worst_state[i], 0) << "state element " << i << " reached " << state_at_worst[i]
                                   << ", outside [" << r.lo << ", " << r.hi << "]";
    }
  }
}

TEST(RandomPolicySoak, ThousandEpisodesPerTaskStayFiniteAndInBounds) {
  for (const Soak& soak : soaks()) run_soak(soak);
}

TEST(RandomPolicySoak, OdePendulumSceneThousandEpisodesStayFiniteAndInBounds) {
  run_soak(ode_soak("pendulum.xml"));
}

TEST(RandomPolicySoak, OdeCartPoleSceneThousandEpisodesStayFiniteAndInBounds) {
  run_soak(ode_soak("cart_pole.xml"));
}

}  // namespace
}  // namespace grl::testing
