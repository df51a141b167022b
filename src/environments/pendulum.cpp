// DC-motor driven inverted pendulum (environment facts, section 1): dynamics/pendulum,
// task/pendulum/swingup and task/pendulum/regulator. theta = 0 is upright.
#include <cmath>

#include "grl/core/math.h"
#include "grl/environments/environment.h"
#include "grl/environments/regulator.h"
#include "grl/environments/rk4.h"

namespace grl {
namespace {

constexpr double kJ = 0.000191, kM = 0.055, kG = 9.81, kL = 0.042, kB = 0.000003, kK = 0.0536,
                 kR = 9.5;
constexpr double kMaxVoltage = 3.0;

class PendulumDynamics : public Dynamics, public Rk4Integrable {
 public:
  // State [theta, omega, t]; actuation [voltage].
  void eval(const Vector& x, const Vector& u, Vector* xd) const override {
    derivative(x.data(), u[0], xd->data());
  }

  bool integrate(double h, int steps, double* x, Eigen::Index n, const Vector& u) const override {
    if (n != 3 || u.size() < 1) return false;
    const double voltage = u[0];
    rk4_steps<3>(h, steps, x, [voltage](const double* s, double* d) { derivative(s, voltage, d); });
    return true;
  }

 private:
  static void derivative(const double* x, double u, double* xd) {
    const double w = x[1];
    xd[0] = w;
    xd[1] = (1.0 / kJ) * (kM * kG * kL * sine(x[0]) - kB * w - (kK * kK / kR) * w + (kK / kR) * u);
    xd[2] = 1.0;
  }
};

GRL_REGISTER_TYPE(PendulumDynamics, "dynamics/pendulum", "Pendulum dynamics based on the DCSC MOPS");

class PendulumSwingupTask : public Task {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Double("timeout", "Episode timeout", 2.99).min(0));
    config->push_back(CRP::Double("randomization", "Level of start state randomization", 0).range(0, 1));
    Task::request(role, config);
  }

  void configure(Configuration& config) override {
    timeout_ = config.get<double>("timeout");
    randomization_ = config.get<double>("randomization");
    const double reward_min = -5 * M_PI * M_PI - 0.1 * (12 * M_PI) * (12 * M_PI) - 9;
    provide(config, Vector2(0, -12 * M_PI), Vector2(2 * M_PI, 12 * M_PI),
            Vector::Constant(1, -kMaxVoltage), Vector::Constant(1, kMaxVoltage), reward_min, 0);
  }

  void start(int test, Vector* state) override {
    state->resize(3);
    (*state)[0] = M_PI;
    if (test == 0 && randomization_ > 0) (*state)[0] += randomization_ * rng().uniform() * 2 * M_PI;
    (*state)[1] = 0;
    (*state)[2] = 0;
  }

  void observe(const Vector& state, Observation* obs, int* terminal) const override {
    obs->v.resize(2);
    obs->v[0] = wrap_positive(state[0] + M_PI);
    obs->v[1] = state[1];
    obs->absorbing = false;
    *terminal = state[2] > timeout_ ? kTimeout : kContinue;
  }

  void evaluate(const Vector& state, const Vector& action, const Vector& next,
                double* reward) const override {
    const double a = upright_distance(next[0]);
    double r = -5 * a * a - 0.1 * next[1] * next[1] - action[0] * action[0];
    const double dt = next[2] - state[2];
    if (dt != 1) r *= dt / 0.03;  // per-step normalisation to the 0.03 s reference step
    *reward = r;
  }

  bool actuate(const Vector& prev, const Vector& state, const Vector& action,
               Vector* actuation) const override {
    actuation->resize(1);
    (*actuation)[0] = std::clamp(action[0], -kMaxVoltage, kMaxVoltage);
    return true;
  }

  bool invert(const Observation& obs, Vector* state, double time) const override {
    state->resize(3);
    (*state)[0] = obs.v[0] - M_PI;
    (*state)[1] = obs.v[1];
    (*state)[2] = time;
    return true;
  }

  bool reward_hessian(const Vector& state, const Vector& action, Matrix* hessian) const override {
    *hessian = Vector3(-5, -0.1, -1).asDiagonal();
    return true;
  }

 private:
  static Vector Vector2(double a, double b) {
    Vector v(2);
    v << a, b;
    return v;
  }
  static Vector Vector3(double a, double b, double c) {
    Vector v(3);
    v << a, b, c;
    return v;
  }
  double timeout_ = 2.99, randomization_ = 0;
};

GRL_REGISTER_TYPE(PendulumSwingupTask, "task/pendulum/swingup", "Pendulum swing-up task");

class PendulumRegulatorTask : public RegulatorTask {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    RegulatorTask::request(role, config);
    Vector start(2), stddev(2), q(2);
    start << M_PI, 0;
    stddev << 0.1, 0;
    q << 1, 0;
    config->push_back(CRP::Vec("start", "Starting state", start));
    config->push_back(CRP::Vec("goal", "Goal state", Vector::Zero(2)));
    config->push_back(CRP::Vec("stddev", "Starting state standard deviation", stddev));
    config->push_back(CRP::Vec("q", "Q (state cost) matrix diagonal", q));
    config->push_back(CRP::Vec("r", "R (action cost) matrix diagonal", Vector::Constant(1, 0.01)));
    config->push_back(CRP::Double("timeout", "Episode timeout", 3).min(0));
  }

  void configure(Configuration& config) override {
    RegulatorTask::configure(config);
    if (dims() != 2 || r_.size() != 1)
      throw ConfigError("the pendulum regulator needs a 2-element state and a 1-element r", path());
    Vector omin(2), omax(2);
    omin << -M_PI, -12 * M_PI;
    omax << M_PI, 12 * M_PI;
    provide(config, omin, omax, Vector::Constant(1, -kMaxVoltage),
            Vector::Constant(1, kMaxVoltage), -1000, 0);
  }

  bool actuate(const Vector& prev, const Vector& state, const Vector& action,
               Vector* actuation) const override {
    actuation->resize(1);
    (*actuation)[0] = std::clamp(action[0], -kMaxVoltage, kMaxVoltage);
    return true;
  }
};

GRL_REGISTER_TYPE(PendulumRegulatorTask, "task/pendulum/regulator", "Pendulum regulator task");

}  // namespace
}  // namespace grl
