// Planar bi-rotor (environment facts, section 10): dynamics/flyer2d and task/flyer2d/regulator.
#include <cmath>

#include "grl/core/component.h"
#include "grl/environments/environment.h"
#include "grl/environments/regulator.h"

namespace grl {
namespace {

constexpr double kM = 0.1, kG = 9.81, kL = 0.1, kI = kM * 4 * kL * kL / 12;

// Zeroes motion that leaves `limit` outward (the end-stop rule).
inline void stop_outward(double pos, double lo, double hi, double* rate, double* acc) {
  if (pos > hi && *rate > 0) {
    *rate = 0;
    if (*acc > 0) *acc = 0;
  } else if (pos < lo && *rate < 0) {
    *rate = 0;
    if (*acc < 0) *acc = 0;
  }
}

// State [x, y, theta, xd, yd, thetad, t]; actuation [u1, u2] added to a 1 N base thrust.
class Flyer2dDynamics : public Dynamics {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(
        CRP::Int("obstacle", "Block upward motion under the obstacle", 0).range(0, 1));
  }

  void configure(Configuration& config) override { obstacle_ = config.get<bool>("obstacle"); }

  void eval(const Vector& s, const Vector& u, Vector* xd) const override {
    const double thrust = 1 + u[0] + u[1];
    const double th = s[2];
    double xrate = s[3], yrate = s[4];
    double xacc = -thrust * std::sin(th) / kM;
    double yacc = thrust * std::cos(th) / kM - kG;
    const double thacc = (u[1] - u[0]) * kL / kI;
    stop_outward(s[0], -1, 1, &xrate, &xacc);
    stop_outward(s[1], -1, 1, &yrate, &yacc);
    if (obstacle_ && s[0] > -0.4 && s[0] < 0.1 && s[1] > -0.3 && s[1] < -0.2 && yrate > 0) {
      yrate = 0;
      if (yacc > 0) yacc = 0;
    }
    (*xd)[0] = xrate;
    (*xd)[1] = yrate;
    (*xd)[2] = s[5];
    (*xd)[3] = xacc;
    (*xd)[4] = yacc;
    (*xd)[5] = thacc;
    (*xd)[6] = 1;
  }

 private:
  bool obstacle_ = false;
};

GRL_REGISTER_TYPE(Flyer2dDynamics, "dynamics/flyer2d", "2D flyer dynamics");

class Flyer2dRegulatorTask : public RegulatorTask {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    RegulatorTask::request(role, config);
    request_defaults(config, Vector::Zero(6), Vector::Zero(6),
                     make_vector({0.1, 0.1, 0.1, 0, 0, 0}), make_vector({1, 1, 1, 0, 0, 0}),
                     make_vector({0.01, 0.01}), 2.99);
    config->push_back(CRP::Double("action_range", "Range of allowed actions", 1).min(0));
  }

  void configure(Configuration& config) override {
    RegulatorTask::configure(config);
    require_sizes(6, 2, "flyer2d");
    const double w = config.get<double>("action_range");
    provide(config, make_vector({-1, -1, -M_PI, -10, -10, -10 * M_PI}),
            make_vector({1, 1, M_PI, 10, 10, 10 * M_PI}), make_vector({-w / 2, -w / 2}),
            make_vector({w / 2, w / 2}), -1000, 0);
  }

  void observe(const Vector& s, Observation* obs, int* terminal) const override {
    require_state_size(s, 7, "flyer2d", path());
    obs->v = s.head(6);
    obs->v[2] = wrap_centered(s[2]);
    obs->absorbing = false;
    *terminal = regulator_terminal(s);
    if (std::fabs(s[0]) >= 1 || std::fabs(s[1]) >= 1) *terminal = kTimeout;
  }

  void evaluate(const Vector& s, const Vector& a, const Vector& next,
                double* reward) const override {
    scratch_ = s.head(6);
    scratch_[2] = std::fmod(s[2], M_PI);
    *reward = regulator_reward(scratch_, a);
  }

 private:
  mutable Vector scratch_;
};

GRL_REGISTER_TYPE(Flyer2dRegulatorTask, "task/flyer2d/regulator", "2D flyer regulator task");

}  // namespace
}  // namespace grl
