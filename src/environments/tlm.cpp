// Two-link manipulator in the horizontal plane (environment facts, section 12): dynamics/tlm,
// task/tlm/balancing, task/tlm/regulator and task/tlm/reaching. No gravity; viscous joints.
#include <cmath>

#include "grl/core/component.h"
#include "grl/environments/environment.h"
#include "grl/environments/regulator.h"

namespace grl {
namespace {

constexpr double kL = 0.4, kM1 = 1.25, kM2 = 0.8, kI1 = 0.066, kI2 = 0.043, kC1 = 0.2, kC2 = 0.2,
                 kB1 = 0.08, kB2 = 0.02;
constexpr double kP1 = kM1 * kC1 * kC1 + kM2 * kL * kL + kI1, kP2 = kM2 * kC2 * kC2 + kI2,
                 kP3 = kM2 * kL * kC2;
constexpr double kMaxVel = 2 * M_PI;

// State [a1, a2, a1d, a2d, t]; actuation [tau1, tau2].
class TlmDynamics : public Dynamics {
 public:
  void eval(const Vector& s, const Vector& u, Vector* xd) const override {
    const double c2 = std::cos(s[1]), s2 = std::sin(s[1]);
    const double w1 = s[2], w2 = s[3];
    const double m11 = kP1 + kP2 + 2 * kP3 * c2, m12 = kP2 + kP3 * c2, m22 = kP2;
    const double r1 = u[0] - ((kB1 - kP3 * w2 * s2) * w1 - kP3 * (w1 + w2) * s2 * w2);
    const double r2 = u[1] - (kP3 * w1 * s2 * w1 + kB2 * w2);
    const double det = m11 * m22 - m12 * m12;
    double a1 = (m22 * r1 - m12 * r2) / det;
    double a2 = (m11 * r2 - m12 * r1) / det;
    if ((w1 > kMaxVel && a1 > 0) || (w1 < -kMaxVel && a1 < 0)) a1 = 0;
    if ((w2 > kMaxVel && a2 > 0) || (w2 < -kMaxVel && a2 < 0)) a2 = 0;
    (*xd)[0] = w1;
    (*xd)[1] = w2;
    (*xd)[2] = a1;
    (*xd)[3] = a2;
    (*xd)[4] = 1;
  }
};

GRL_REGISTER_TYPE(TlmDynamics, "dynamics/tlm", "Two-link manipulator dynamics");

const Vector& tlm_action_max() {
  static const Vector v = make_vector({1.5, 1});
  return v;
}

class TlmBalancingTask : public Task {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    Task::request(role, config);
  }

  void configure(Configuration& config) override {
    provide(config, make_vector({0, 0, -kMaxVel, -kMaxVel}),
            make_vector({2 * M_PI, 2 * M_PI, kMaxVel, kMaxVel}), -tlm_action_max(),
            tlm_action_max(), -2 * M_PI * M_PI - 0.1 * kMaxVel * kMaxVel, 0);
  }

  void start(int test, Vector* state) override {
    state->setZero(5);
    (*state)[0] = rng().uniform(0, 2 * M_PI);
    (*state)[1] = rng().uniform(0, 2 * M_PI);
  }

  void observe(const Vector& s, Observation* obs, int* terminal) const override {
    require_state_size(s, 5, "two-link manipulator", path());
    obs->v.resize(4);
    obs->v << wrap_positive(s[0] + M_PI), wrap_positive(s[1] + M_PI), s[2], s[3];
    obs->absorbing = false;
    *terminal = s[4] > kTimeout_ ? kTimeout : kContinue;
  }

  void evaluate(const Vector& s, const Vector& a, const Vector& next,
                double* reward) const override {
    const double a1 = upright_distance(next[0]), a2 = upright_distance(next[1]);
    *reward = -a1 * a1 - 0.05 * next[2] * next[2] - a2 * a2 - 0.05 * next[3] * next[3];
  }

  bool invert(const Observation& obs, Vector* state, double time) const override {
    state->resize(5);
    *state << obs.v[0] - M_PI, obs.v[1] - M_PI, obs.v[2], obs.v[3], time;
    return true;
  }

  static constexpr double kTimeout_ = 3;
};

GRL_REGISTER_TYPE(TlmBalancingTask, "task/tlm/balancing", "Two-link manipulator balancing task");

// Regulator on angle-normalised states (observation and reward).
class TlmRegulatorTask : public TwoLinkRegulatorTask {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    RegulatorTask::request(role, config);
    request_defaults(config, make_vector({M_PI, 0, 0, 0}), Vector::Zero(4),
                     make_vector({M_PI / 2, M_PI / 2, 0, 0}), make_vector({1, 1, 0.05, 0.05}),
                     make_vector({0.01, 0.01}), 10);
  }

  void configure(Configuration& config) override {
    configure_two_link(config, 2, "two-link manipulator", kMaxVel, kMaxVel, -tlm_action_max(),
                       tlm_action_max());
  }
};

GRL_REGISTER_TYPE(TlmRegulatorTask, "task/tlm/regulator", "Two-link manipulator regulator task");

// Reach a goal drawn per episode (radius 0.8 U, angle U(0, 2 pi)). The dynamics own the state
// layout, so the task keeps the episode's goal itself; the observation adds goal - effector.
class TlmReachingTask : public Task {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    Task::request(role, config);
  }

  void configure(Configuration& config) override {
    provide(config, make_vector({-M_PI, -M_PI, -kMaxVel, -kMaxVel, -1.6, -1.6}),
            make_vector({M_PI, M_PI, kMaxVel, kMaxVel, 1.6, 1.6}), -tlm_action_max(),
            tlm_action_max(), -1.6 * 1.6 * 2, 0);
  }

  void start(int test, Vector* state) override {
    state->setZero(5);
    const double radius = 0.8 * rng().uniform(), angle = rng().uniform(0, 2 * M_PI);
    goal_x_ = radius * std::cos(angle);
    goal_y_ = radius * std::sin(angle);
  }

  void observe(const Vector& s, Observation* obs, int* terminal) const override {
    require_state_size(s, 5, "two-link manipulator", path());
    double px, py;
    effector(s, &px, &py);
    obs->v.resize(6);
    obs->v << wrap_centered(s[0]), wrap_centered(s[1]), s[2], s[3], goal_x_ - px, goal_y_ - py;
    obs->absorbing = false;
    *terminal = s[4] > kTimeout_ ? kTimeout : kContinue;
  }

  void evaluate(const Vector& s, const Vector& a, const Vector& next,
                double* reward) const override {
    double px, py;
    effector(s, &px, &py);
    *reward = -((goal_x_ - px) * (goal_x_ - px) + (goal_y_ - py) * (goal_y_ - py));
  }

  static void effector(const Vector& s, double* px, double* py) {
    const double phi1 = s[0] + M_PI / 2;
    *px = 0.4 * (std::cos(phi1) + std::cos(phi1 + s[1]));
    *py = 0.4 * (std::sin(phi1) + std::sin(phi1 + s[1]));
  }
  static constexpr double kTimeout_ = 3;

 private:
  double goal_x_ = 0, goal_y_ = 0;
};

GRL_REGISTER_TYPE(TlmReachingTask, "task/tlm/reaching", "Two-link manipulator reaching task");

}  // namespace
}  // namespace grl
