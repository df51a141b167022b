// mapping/policy/parameterized/pid and mapping/policy/parameterized/pidt: multi-input,
// multi-output PID controllers.
//
// With N inputs and M outputs every gain vector has M*N entries in the manual's layout
// [out1_in1, ..., out1_inN, ..., outM_in1, ..., outM_inN] (index o*N + i). Per control step,
// with e_i = setpoint_i - x_i:
//
//   I_oi <- clip(I_oi + e_i, -il_oi, il_oi)
//   u_o   = sum_i p_oi e_i + i_oi I_oi + d_oi (e_i - e_i,prev)     (no D term at an episode start)
//   a_o   = clip(u_o, action_min_o, action_max_o)
//
// The gains are per control step (the integral is the sum of the errors of the episode's steps,
// the derivative the difference between consecutive errors), as in the reference. Integrators and
// the previous error are cleared at every episode start (time 0). An empty gain vector is all
// zeros; an empty `il` means no integration limit. For pidt the setpoint is read from the
// `trajectory` mapping at the episode time.
#include <cmath>

#include "grl/core/text.h"
#include "grl/policies/policy.h"

namespace grl {
namespace {

class PidPolicyBase : public ParameterizedPolicy {
 public:
  static void request_gains(ConfigurationRequest* config) {
    config->push_back(CRP::Vec("p", "P gains ([out1_in1, ..., out1_inN, ..., outN_in1, ..., outN_inN])", Vector()).online());
    config->push_back(CRP::Vec("i", "I gains", Vector()).online());
    config->push_back(CRP::Vec("d", "D gains (use P gain on velocity instead, if available)", Vector()).online());
    config->push_back(CRP::Vec("il", "Integration limits", Vector()).min(0).online());
    config->push_back(CRP::Vec("action_min", "vector.action_min", "Lower limit on actions", Vector()).system());
    config->push_back(CRP::Vec("action_max", "vector.action_max", "Upper limit on actions", Vector()).system());
  }

  void configure_gains(Configuration& config, Eigen::Index inputs, Eigen::Index outputs) {
    inputs_ = inputs;
    outputs_ = outputs;
    const Eigen::Index n = inputs_ * outputs_;
    p_ = gains(config.get<Vector>("p"), "p", n, 0);
    i_ = gains(config.get<Vector>("i"), "i", n, 0);
    d_ = gains(config.get<Vector>("d"), "d", n, 0);
    il_ = gains(config.get<Vector>("il"), "il", n, kInf);
    action_min_ = config.get<Vector>("action_min");
    action_max_ = config.get<Vector>("action_max");
    if (action_min_.size() != 0 && action_min_.size() != outputs_) {
      throw ConfigError("'action_min' has " + std::to_string(action_min_.size()) + " elements but there are " +
                            std::to_string(outputs_) + " outputs",
                        path());
    }
    if (action_max_.size() != 0 && action_max_.size() != outputs_) {
      throw ConfigError("'action_max' has " + std::to_string(action_max_.size()) + " elements but there are " +
                            std::to_string(outputs_) + " outputs",
                        path());
    }
    integral_.setZero(n);
    error_.setZero(inputs_);
    prev_error_.setZero(inputs_);
  }

  void reconfigure(const Configuration& config) override {
    const Eigen::Index n = inputs_ * outputs_;
    if (config.has("p")) p_ = gains(config.get<Vector>("p"), "p", n, 0);
    if (config.has("i")) i_ = gains(config.get<Vector>("i"), "i", n, 0);
    if (config.has("d")) d_ = gains(config.get<Vector>("d"), "d", n, 0);
    if (config.has("il")) il_ = gains(config.get<Vector>("il"), "il", n, kInf);
    if (config.get<std::string>("action", "") == "reset") integral_.setZero();
  }

  size_t size() const override { return static_cast<size_t>(3 * inputs_ * outputs_); }

  Vector params() const override {
    Vector v(3 * p_.size());
    v << p_, i_, d_;
    return v;
  }

  void set_params(const Vector& params) override {
    if (static_cast<size_t>(params.size()) != size()) {
      throw ConfigError("expected " + std::to_string(size()) + " parameters (p, i, d), found " +
                            std::to_string(params.size()),
                        path());
    }
    const Eigen::Index n = p_.size();
    p_ = params.segment(0, n);
    i_ = params.segment(n, n);
    d_ = params.segment(2 * n, n);
  }

 protected:
  // One controller step towards `setpoint` (sizes already checked).
  void control(double time, const Vector& setpoint, const Vector& x, Action* out) {
    const bool first = time == 0;
    if (first) integral_.setZero();
    error_ = setpoint - x;
    if (out->v.size() != outputs_) out->v.resize(outputs_);
    for (Eigen::Index o = 0; o < outputs_; ++o) {
      double u = 0;
      for (Eigen::Index in = 0; in < inputs_; ++in) {
        const Eigen::Index k = o * inputs_ + in;
        const double e = error_[in];
        integral_[k] = std::clamp(integral_[k] + e, -il_[k], il_[k]);
        u += p_[k] * e + i_[k] * integral_[k];
        if (!first) u += d_[k] * (e - prev_error_[in]);
      }
      if (action_min_.size()) u = std::max(u, action_min_[o]);
      if (action_max_.size()) u = std::min(u, action_max_[o]);
      out->v[o] = u;
    }
    prev_error_ = error_;
    out->type = ActionType::kGreedy;
  }

  void check_input(const Vector& x) const {
    if (x.size() != inputs_) {
      throw ConfigError("the controller has " + std::to_string(inputs_) + " inputs but the observation has " +
                            std::to_string(x.size()) + " elements",
                        path());
    }
  }

  Eigen::Index inputs_ = 0, outputs_ = 0;

 private:
  Vector gains(const Vector& v, const char* name, Eigen::Index n, double fill) const {
    if (v.size() == 0) return Vector::Constant(n, fill);
    if (v.size() != n) {
      throw ConfigError(std::string("'") + name + "' should have outputs x inputs = " + std::to_string(n) +
                            " elements, found " + std::to_string(v.size()) + " (" + text::format_vector(v) + ")",
                        path());
    }
    return v;
  }

  Vector p_, i_, d_, il_, action_min_, action_max_;
  Vector integral_, error_, prev_error_;
};

class PidPolicy : public PidPolicyBase {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Vec("setpoint", "Setpoint", Vector()));
    config->push_back(CRP::Int("outputs", "int.action_dims", "Number of outputs", 1).min(1).system());
    request_gains(config);
  }

  void configure(Configuration& config) override {
    setpoint_ = config.get<Vector>("setpoint");
    if (setpoint_.size() == 0) throw ConfigError("'setpoint' is empty: give one value per input", path());
    configure_gains(config, setpoint_.size(), config.get<int64_t>("outputs"));
  }

  void act(double time, const Observation& in, Action* out) override {
    check_input(in.v);
    control(time, setpoint_, in.v, out);
  }

 private:
  Vector setpoint_;
};

GRL_REGISTER_TYPE(PidPolicy, "mapping/policy/parameterized/pid",
                  "Parameterized policy based on a proportional-integral-derivative controller",
                  "policy/parameterized/pid");

class PidtPolicy : public PidPolicyBase {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Obj("trajectory", "mapping", "Maps time to setpoints"));
    config->push_back(CRP::Int("inputs", "int.observation_dims", "Number of inputs", 1).min(1).system());
    config->push_back(CRP::Int("outputs", "int.action_dims", "Number of outputs", 1).min(1).system());
    request_gains(config);
  }

  void configure(Configuration& config) override {
    trajectory_ = &config.require<Mapping>("trajectory");
    configure_gains(config, config.get<int64_t>("inputs"), config.get<int64_t>("outputs"));
    time_.resize(1);
  }

  void act(double time, const Observation& in, Action* out) override {
    check_input(in.v);
    time_[0] = time;
    trajectory_->read(time_, &setpoint_);
    if (setpoint_.size() != inputs_) {
      throw ConfigError("the trajectory gives " + std::to_string(setpoint_.size()) + " setpoints but there are " +
                            std::to_string(inputs_) + " inputs",
                        path());
    }
    control(time, setpoint_, in.v, out);
  }

 private:
  Mapping* trajectory_ = nullptr;
  Vector time_, setpoint_;
};

GRL_REGISTER_TYPE(PidtPolicy, "mapping/policy/parameterized/pidt",
                  "Parameterized policy based on a proportional-integral-derivative controller for "
                  "trajectory tracking",
                  "policy/parameterized/pidt");

}  // namespace
}  // namespace grl
