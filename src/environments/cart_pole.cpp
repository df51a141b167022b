// Cart-pole (environment facts, section 2): dynamics/cart_pole, task/cart_pole/swingup,
// task/cart_pole/balancing and task/cart_pole/regulator. theta = 0 is upright.
//
// The centripetal term uses the pole's angular velocity (m_p l omega^2 sin theta). The reference
// reads the angle there instead; see docs/environments.md.
#include <cmath>

#include "grl/core/component.h"
#include "grl/environments/environment.h"
#include "grl/environments/regulator.h"

namespace grl {
namespace {

constexpr double kG = 9.8, kMc = 1.0, kMp = 0.1, kM = kMc + kMp, kL = 0.5, kMpL = kMp * kL;
constexpr double kEndStop = 2.4;
constexpr double kMaxForce = 15;
constexpr double kDeg = M_PI / 180;

// State [x, theta, xd, omega, t] (end_stop = 1) or [theta, omega, t] (end_stop = 0).
class CartPoleDynamics : public Dynamics {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(
        CRP::Int("end_stop", "Model the cart's end stops (5-D state) or only the pole (3-D)", 1)
            .range(0, 1));
  }

  void configure(Configuration& config) override { end_stop_ = config.get<bool>("end_stop"); }

  void eval(const Vector& s, const Vector& u, Vector* xd) const override {
    const double f = u[0];
    const double th = end_stop_ ? s[1] : s[0];
    const double w = end_stop_ ? s[3] : s[1];
    const double sth = std::sin(th), cth = std::cos(th);
    const double temp = (f + kMpL * w * w * sth) / kM;
    const double thacc = (kG * sth - cth * temp) / (kL * (4.0 / 3.0 - kMp * cth * cth / kM));
    if (!end_stop_) {
      (*xd)[0] = w;
      (*xd)[1] = thacc;
      (*xd)[2] = 1;
      return;
    }
    double xacc = temp - kMpL * thacc * cth / kM;
    double xdot = s[2];
    if (s[0] > kEndStop && s[2] > 0) {
      xdot = 0;
      if (xacc > 0) xacc = 0;
    } else if (s[0] < -kEndStop && s[2] < 0) {
      xdot = 0;
      if (xacc < 0) xacc = 0;
    }
    (*xd)[0] = xdot;
    (*xd)[1] = w;
    (*xd)[2] = xacc;
    (*xd)[3] = thacc;
    (*xd)[4] = 1;
  }

 private:
  bool end_stop_ = true;
};

GRL_REGISTER_TYPE(CartPoleDynamics, "dynamics/cart_pole", "Cart-pole dynamics from Barto et al.");

class CartPoleSwingupTask : public Task {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Double("timeout", "Episode timeout", 9.99).min(0));
    config->push_back(CRP::Double("randomization", "Start state randomization", 0).range(0, 1));
    config->push_back(CRP::Int("shaping", "Whether to use reward shaping", 0).range(0, 1));
    config->push_back(CRP::Double("gamma", "Discount rate for reward shaping", 1).range(0, 1));
    config->push_back(
        CRP::Int("end_stop_penalty", "Terminate episode with penalty when end stop is reached", 1)
            .range(0, 1));
    config->push_back(CRP::Double("action_penalty", "Penalty for actions", 0).min(0));
    Task::request(role, config);
  }

  void configure(Configuration& config) override {
    timeout_ = config.get<double>("timeout");
    randomization_ = config.get<double>("randomization");
    shaping_ = config.get<bool>("shaping");
    gamma_ = config.get<double>("gamma");
    end_stop_penalty_ = config.get<bool>("end_stop_penalty");
    action_penalty_ = config.get<double>("action_penalty");
    const double potential_min =
        -2 * kEndStop * kEndStop - 0.1 * 10 * 10 - M_PI * M_PI - 0.1 * (5 * M_PI) * (5 * M_PI);
    provide(config, make_vector({-kEndStop, 0, -10, -5 * M_PI}),
            make_vector({kEndStop, 2 * M_PI, 10, 5 * M_PI}), make_vector({-kMaxForce}),
            make_vector({kMaxForce}),
            potential_min - 2 * action_penalty_ - 10000 * end_stop_penalty_, shaping_ ? 1 : 0);
  }

  void start(int test, Vector* state) override {
    state->setZero(5);
    (*state)[1] = M_PI + randomization_ * (0.1 * rng().uniform() - 0.05);
  }

  void observe(const Vector& s, Observation* obs, int* terminal) const override {
    require_state_size(s, 5, "cart-pole (with end stops)", path());
    obs->v.resize(4);
    obs->v << s[0], wrap_positive(s[1] + M_PI), s[2], s[3];
    if (end_stop_penalty_ && failed(s)) {
      *terminal = kAbsorbing;
    } else {
      *terminal = s[4] > timeout_ ? kTimeout : kContinue;
    }
    obs->absorbing = *terminal == kAbsorbing;
  }

  void evaluate(const Vector& s, const Vector& a, const Vector& next,
                double* reward) const override {
    if (shaping_) {
      *reward = std::pow(gamma_, next[4] - s[4]) * potential(next) - potential(s) +
                (succeeded(next) ? 1 : 0) - (end_stop_penalty_ && failed(next) ? 100 : 0);
    } else {
      const double u = a[0] / kMaxForce;
      *reward = potential(next) - action_penalty_ * 2 * u * u -
                (end_stop_penalty_ && failed(next) ? 10000 : 0);
    }
  }

  bool invert(const Observation& obs, Vector* state, double time) const override {
    state->resize(5);
    *state << obs.v[0], obs.v[1] - M_PI, obs.v[2], obs.v[3], time;
    return true;
  }

  bool reward_hessian(const Vector& state, const Vector& action, Matrix* hessian) const override {
    if (shaping_) return false;
    *hessian = make_vector({-2, -1, -0.1, -0.1, -2.0 / 225}).asDiagonal();
    return true;
  }

  static bool failed(const Vector& s) { return std::fabs(s[0]) > kEndStop; }
  static bool succeeded(const Vector& s) {
    return std::fabs(s[0]) < 0.1 && std::fabs(s[2]) < 0.5 &&
           std::fabs(upright_distance(s[1])) < 5 * kDeg && std::fabs(s[3]) < 25 * kDeg;
  }
  static double potential(const Vector& s) {
    const double a = upright_distance(s[1]);
    return -2 * s[0] * s[0] - 0.1 * s[2] * s[2] - a * a - 0.1 * s[3] * s[3];
  }

 private:
  double timeout_ = 9.99, randomization_ = 0, gamma_ = 1, action_penalty_ = 0;
  bool shaping_ = false, end_stop_penalty_ = true;
};

GRL_REGISTER_TYPE(CartPoleSwingupTask, "task/cart_pole/swingup", "Cart-pole swing-up task");

class CartPoleBalancingTask : public Task {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Double("timeout", "Episode timeout", 9.99).min(0));
    Task::request(role, config);
  }

  void configure(Configuration& config) override {
    timeout_ = config.get<double>("timeout");
    provide(config, make_vector({-kEndStop, -12 * kDeg, -5, -M_PI}),
            make_vector({kEndStop, 12 * kDeg, 5, M_PI}), make_vector({-kMaxForce}),
            make_vector({kMaxForce}), 0, 1);
  }

  void start(int test, Vector* state) override {
    state->setZero(5);
    (*state)[1] = 0.1 * rng().uniform() - 0.05;
  }

  void observe(const Vector& s, Observation* obs, int* terminal) const override {
    require_state_size(s, 5, "cart-pole (with end stops)", path());
    obs->v = s.head(4);
    if (failed(s)) {
      *terminal = kAbsorbing;
    } else {
      *terminal = s[4] > timeout_ ? kTimeout : kContinue;
    }
    obs->absorbing = *terminal == kAbsorbing;
  }

  void evaluate(const Vector& s, const Vector& a, const Vector& next,
                double* reward) const override {
    if (failed(next)) {
      *reward = 0;
    } else {
      *reward = 1 - (std::fabs(s[0]) + std::fabs(s[1])) / (kEndStop + 12 * kDeg);
    }
  }

  bool invert(const Observation& obs, Vector* state, double time) const override {
    state->resize(5);
    *state << obs.v.head(4), time;
    return true;
  }

  static bool failed(const Vector& s) {
    return std::fabs(s[0]) > kEndStop || std::fabs(s[1]) > 12 * kDeg;
  }

 private:
  double timeout_ = 9.99;
};

GRL_REGISTER_TYPE(CartPoleBalancingTask, "task/cart_pole/balancing", "Cart-pole balancing task");

class CartPoleRegulatorTask : public RegulatorTask {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    RegulatorTask::request(role, config);
    request_defaults(config, Vector::Zero(4), Vector::Zero(4), make_vector({0.1, 0.1, 0, 0}),
                     make_vector({1, 1, 0, 0}), make_vector({0.01}), 9.99);
  }

  void configure(Configuration& config) override {
    RegulatorTask::configure(config);
    require_sizes(4, 1, "cart-pole");
    provide(config, make_vector({-kEndStop, -M_PI, -10, -5 * M_PI}),
            make_vector({kEndStop, M_PI, 10, 5 * M_PI}), make_vector({-kMaxForce}),
            make_vector({kMaxForce}), -1000, 0);
  }
};

GRL_REGISTER_TYPE(CartPoleRegulatorTask, "task/cart_pole/regulator", "Cart-pole regulator task");

}  // namespace
}  // namespace grl
