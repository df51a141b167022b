// Acrobot (environment facts, section 4): dynamics/acrobot, task/acrobot/balancing and
// task/acrobot/regulator. theta1 = 0 hangs down, theta1 = pi is upright; theta2 is relative.
//
// The Coriolis term of the second joint uses theta1-dot squared (Sutton & Barto); the reference
// squares theta2-dot there. See docs/environments.md.
#include <cmath>

#include "grl/core/component.h"
#include "grl/environments/environment.h"
#include "grl/environments/regulator.h"

namespace grl {
namespace {

constexpr double kL1 = 1, kM1 = 1, kM2 = 1, kLc1 = 0.5, kLc2 = 0.5, kI1 = 1, kI2 = 1, kG = 9.8;
constexpr double kMaxVel1 = 4 * M_PI, kMaxVel2 = 9 * M_PI;
constexpr double kDeg = M_PI / 180;

// State [theta1, theta2, theta1d, theta2d, t]; actuation [torque on joint 2].
class AcrobotDynamics : public Dynamics {
 public:
  void eval(const Vector& s, const Vector& u, Vector* xd) const override {
    const double t1 = s[0], t2 = s[1], w1 = s[2], w2 = s[3];
    const double s2 = std::sin(t2), c2 = std::cos(t2);
    const double phi2 = kM2 * kLc2 * kG * std::cos(t1 + t2 - M_PI / 2);
    const double phi1 = -kM2 * kL1 * kLc2 * w2 * w2 * s2 - 2 * kM2 * kL1 * kLc2 * w2 * w1 * s2 +
                        (kM1 * kLc1 + kM2 * kL1) * kG * std::cos(t1 - M_PI / 2) + phi2;
    const double d2 = kM2 * (kLc2 * kLc2 + kL1 * kLc2 * c2) + kI2;
    const double d1 =
        kM1 * kLc1 * kLc1 + kM2 * (kL1 * kL1 + kLc2 * kLc2 + 2 * kL1 * kLc2 * c2) + kI1 + kI2;
    double a2 = (u[0] + d2 / d1 * phi1 - kM2 * kL1 * kLc2 * w1 * w1 * s2 - phi2) /
                (kM2 * kLc2 * kLc2 + kI2 - d2 * d2 / d1);
    double a1 = -(d2 * a2 + phi1) / d1;
    if (w1 > kMaxVel1) a1 = std::min(a1, 0.0);
    if (w1 < -kMaxVel1) a1 = std::max(a1, 0.0);
    if (w2 > kMaxVel2) a2 = std::min(a2, 0.0);
    if (w2 < -kMaxVel2) a2 = std::max(a2, 0.0);
    (*xd)[0] = w1;
    (*xd)[1] = w2;
    (*xd)[2] = a1;
    (*xd)[3] = a2;
    (*xd)[4] = 1;
  }
};

GRL_REGISTER_TYPE(AcrobotDynamics, "dynamics/acrobot", "Acrobot dynamics");

class AcrobotBalancingTask : public Task {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    Task::request(role, config);
  }

  void configure(Configuration& config) override {
    provide(config, make_vector({M_PI - 12 * kDeg, -12 * kDeg, -0.6, -1.1}),
            make_vector({M_PI + 12 * kDeg, 12 * kDeg, 0.6, 1.1}), make_vector({-1}),
            make_vector({1}), 0, 1);
  }

  void start(int test, Vector* state) override {
    state->setZero(5);
    (*state)[0] = M_PI + rng().uniform() * 0.01 - 0.005;
    (*state)[1] = rng().uniform() * 0.01 - 0.005;
  }

  void observe(const Vector& s, Observation* obs, int* terminal) const override {
    require_state_size(s, 5, "acrobot", path());
    obs->v = s.head(4);
    *terminal = failed(s) ? kAbsorbing : (s[4] > kTimeout_ ? kTimeout : kContinue);
    obs->absorbing = *terminal == kAbsorbing;
  }

  void evaluate(const Vector& s, const Vector& a, const Vector& next,
                double* reward) const override {
    *reward = failed(next) ? 0 : 1;
  }

  bool invert(const Observation& obs, Vector* state, double time) const override {
    state->resize(5);
    *state << obs.v.head(4), time;
    return true;
  }

  static bool failed(const Vector& s) {
    return std::fabs(s[0] - M_PI) > 12 * kDeg || std::fabs(s[1]) > 12 * kDeg;
  }
  static constexpr double kTimeout_ = 20;
};

GRL_REGISTER_TYPE(AcrobotBalancingTask, "task/acrobot/balancing", "Acrobot balancing task");

// Angles are normalised into [-pi, pi) for the observation and the reward, as in the reference
// (with the default goal theta1 = pi this puts the cost discontinuity at the goal; see
// docs/environments.md).
class AcrobotRegulatorTask : public TwoLinkRegulatorTask {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    RegulatorTask::request(role, config);
    request_defaults(config, make_vector({M_PI, 0, 0, 0}), make_vector({M_PI, 0, 0, 0}),
                     make_vector({0.005, 0.005, 0, 0}), make_vector({1, 1, 0, 0}),
                     make_vector({0.01}), 20);
  }

  void configure(Configuration& config) override {
    configure_two_link(config, 1, "acrobot", kMaxVel1, kMaxVel2, make_vector({-1}),
                       make_vector({1}));
  }
};

GRL_REGISTER_TYPE(AcrobotRegulatorTask, "task/acrobot/regulator", "Acrobot regulator task");

}  // namespace
}  // namespace grl
