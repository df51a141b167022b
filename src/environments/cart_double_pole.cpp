// Cart-double-pole (environment facts, section 3): dynamics/cart_double_pole,
// task/cart_double_pole/balancing, task/cart_double_pole/swingup and
// task/cart_double_pole/regulator. Both pole angles are absolute; 0 is upright.
#include <Eigen/Dense>
#include <cmath>

#include "grl/core/component.h"
#include "grl/environments/environment.h"
#include "grl/environments/regulator.h"

namespace grl {
namespace {

constexpr double kMc = 0.5, kM1 = 0.5, kM2 = 0.5, kL1 = 0.3, kL2 = 0.3, kLL1 = 2 * kL1,
                 kLL2 = 2 * kL2, kG = 9.82;
constexpr double kJ1 = kM1 * kLL1 * kLL1 / 3, kJ2 = kM2 * kLL2 * kLL2 / 3;
constexpr double kH1 = kMc + kM1 + kM2, kH2 = kM1 * kL1 + kM2 * kLL1, kH3 = kM2 * kL2,
                 kH4 = kM1 * kL1 * kL1 + kM2 * kLL1 * kLL1 + kJ1, kH5 = kM2 * kL2 * kLL1,
                 kH6 = kM2 * kL2 * kL2 + kJ2, kH7 = (kM1 * kL1 + kM2 * kLL1) * kG,
                 kH8 = kM2 * kL2 * kG;
constexpr double kEndStop = 2.4, kMaxForce = 20;

// State [x, theta1, theta2, xd, theta1d, theta2d, t]; actuation [force].
// q'' = M(q)^-1 (U - C(q, q') q' - G(q)).
class CartDoublePoleDynamics : public Dynamics {
 public:
  void eval(const Vector& s, const Vector& u, Vector* xd) const override {
    const double t1 = s[1], t2 = s[2], xdot = s[3], w1 = s[4], w2 = s[5];
    const double c1 = std::cos(t1), s1 = std::sin(t1), c2 = std::cos(t2), s2 = std::sin(t2);
    const double c12 = std::cos(t1 - t2), s12 = std::sin(t1 - t2);
    Eigen::Matrix3d m;
    m << kH1, kH2 * c1, kH3 * c2,  //
        kH2 * c1, kH4, kH5 * c12,  //
        kH3 * c2, kH5 * c12, kH6;
    // U - C q' - G
    Eigen::Vector3d rhs;
    rhs << u[0] - (-kH2 * w1 * s1 * w1 - kH3 * w2 * s2 * w2),  //
        -(kH5 * w2 * s12 * w2) + kH7 * s1,                     //
        -(-kH5 * w1 * s12 * w1) + kH8 * s2;
    Eigen::Vector3d acc = m.ldlt().solve(rhs);
    double x_rate = xdot;
    if (s[0] > kEndStop && xdot > 0) {
      x_rate = 0;
      if (acc[0] > 0) acc[0] = 0;
    } else if (s[0] < -kEndStop && xdot < 0) {
      x_rate = 0;
      if (acc[0] < 0) acc[0] = 0;
    }
    (*xd)[0] = x_rate;
    (*xd)[1] = w1;
    (*xd)[2] = w2;
    (*xd)[3] = acc[0];
    (*xd)[4] = acc[1];
    (*xd)[5] = acc[2];
    (*xd)[6] = 1;
  }
};

GRL_REGISTER_TYPE(CartDoublePoleDynamics, "dynamics/cart_double_pole",
                  "Cart-double-pole dynamics from Zhong and Rock");

class CartDoublePoleBalancingTask : public Task {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Double("timeout", "Episode timeout", 9.99).min(0));
    Task::request(role, config);
  }

  void configure(Configuration& config) override {
    timeout_ = config.get<double>("timeout");
    const Vector max = make_vector({kEndStop, 0.7, 0.7, 5, 5, 5});
    provide(config, -max, max, make_vector({-kMaxForce}), make_vector({kMaxForce}), 0, 6.2);
  }

  void start(int test, Vector* state) override {
    state->setZero(7);
    (*state)[1] = 0.01 * rng().uniform() - 0.005;
  }

  void observe(const Vector& s, Observation* obs, int* terminal) const override {
    require_state_size(s, 7, "cart-double-pole", path());
    obs->v = s.head(6);
    *terminal = failed(s) ? kAbsorbing : (s[6] > timeout_ ? kTimeout : kContinue);
    obs->absorbing = *terminal == kAbsorbing;
  }

  void evaluate(const Vector& s, const Vector& a, const Vector& next,
                double* reward) const override {
    *reward = failed(next) ? 0 : 6.2 - std::fabs(s[0]) - std::fabs(s[1]) - std::fabs(s[2]);
  }

  bool invert(const Observation& obs, Vector* state, double time) const override {
    state->resize(7);
    *state << obs.v.head(6), time;
    return true;
  }

  static bool failed(const Vector& s) {
    return std::fabs(s[0]) > kEndStop || std::fabs(s[1]) > 0.7 || std::fabs(s[2]) > 0.7;
  }

 private:
  double timeout_ = 9.99;
};

GRL_REGISTER_TYPE(CartDoublePoleBalancingTask, "task/cart_double_pole/balancing",
                  "Cart-double-pole balancing task");

// The intended swing-up task (the reference's version cannot run; see docs/environments.md):
// both poles start hanging down, the reward is the cart-pole swing-up potential extended to two
// poles, and reaching an end stop is an absorbing failure with a penalty.
class CartDoublePoleSwingupTask : public Task {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Double("timeout", "Episode timeout", 9.99).min(0));
    config->push_back(CRP::Int("wrap_angles", "Wrap the observed angles into [0, 2pi)", 1).range(0, 1));
    Task::request(role, config);
  }

  void configure(Configuration& config) override {
    timeout_ = config.get<double>("timeout");
    wrap_ = config.get<bool>("wrap_angles");
    const Vector max = make_vector({kEndStop, 2 * M_PI, 2 * M_PI, 10, 5 * M_PI, 5 * M_PI});
    Vector min = -max;
    min[1] = min[2] = 0;
    const double potential_min =
        -2 * kEndStop * kEndStop - 0.1 * 100 - 2 * M_PI * M_PI - 0.2 * (5 * M_PI) * (5 * M_PI);
    provide(config, min, max, make_vector({-kMaxForce}), make_vector({kMaxForce}),
            potential_min - kFailurePenalty, 0);
  }

  void start(int test, Vector* state) override {
    state->setZero(7);
    (*state)[1] = M_PI + 0.1 * rng().uniform() - 0.05;
    (*state)[2] = M_PI;
  }

  void observe(const Vector& s, Observation* obs, int* terminal) const override {
    require_state_size(s, 7, "cart-double-pole", path());
    obs->v.resize(6);
    if (wrap_)
      obs->v << s[0], wrap_positive(s[1] + M_PI), wrap_positive(s[2] + M_PI), s[3], s[4], s[5];
    else
      obs->v << s[0], s[1] + M_PI, s[2] + M_PI, s[3], s[4], s[5];
    *terminal = failed(s) ? kAbsorbing : (s[6] > timeout_ ? kTimeout : kContinue);
    obs->absorbing = *terminal == kAbsorbing;
  }

  void evaluate(const Vector& s, const Vector& a, const Vector& next,
                double* reward) const override {
    const double a1 = upright_distance(s[1]), a2 = upright_distance(s[2]);
    *reward = -2 * s[0] * s[0] - 0.1 * s[3] * s[3] - a1 * a1 - 0.1 * s[4] * s[4] - a2 * a2 -
              0.1 * s[5] * s[5] - (failed(next) ? kFailurePenalty : 0);
  }

  bool invert(const Observation& obs, Vector* state, double time) const override {
    state->resize(7);
    *state << obs.v[0], obs.v[1] - M_PI, obs.v[2] - M_PI, obs.v[3], obs.v[4], obs.v[5], time;
    return true;
  }

  static bool failed(const Vector& s) { return std::fabs(s[0]) > kEndStop; }
  static constexpr double kFailurePenalty = 10000;

 private:
  double timeout_ = 9.99;
  bool wrap_ = true;
};

GRL_REGISTER_TYPE(CartDoublePoleSwingupTask, "task/cart_double_pole/swingup",
                  "Cart-double-pole swing-up task");

class CartDoublePoleRegulatorTask : public RegulatorTask {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    RegulatorTask::request(role, config);
    request_defaults(config, Vector::Zero(6), Vector::Zero(6),
                     make_vector({0.01, 0.01, 0.01, 0, 0, 0}), make_vector({1, 1, 1, 0, 0, 0}),
                     make_vector({0.01}), 9.99);
  }

  void configure(Configuration& config) override {
    RegulatorTask::configure(config);
    require_sizes(6, 1, "cart-double-pole");
    const Vector max = make_vector({kEndStop, M_PI, M_PI, 10, 5 * M_PI, 5 * M_PI});
    provide(config, -max, max, make_vector({-kMaxForce}), make_vector({kMaxForce}), -1000, 0);
  }
};

GRL_REGISTER_TYPE(CartDoublePoleRegulatorTask, "task/cart_double_pole/regulator",
                  "Cart-double-pole regulator task");

}  // namespace
}  // namespace grl
