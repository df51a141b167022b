// The generic regulator task (environment facts 0.5): drive the state to a goal under a
// quadratic, absolute or square-root cost. Concrete tasks (task/<system>/regulator) derive from
// it, give their own defaults in request() and their observation in observe().
#pragma once

#include <cmath>
#include <initializer_list>

#include "grl/environments/environment.h"

namespace grl {

// A vector from a list of numbers: make_vector({1, 2, 3}).
inline Vector make_vector(std::initializer_list<double> values) {
  Vector v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

class RegulatorTask : public Task {
 public:
  enum class Cost { kQuadratic, kAbsolute, kSqrt };

  static void request(const std::string& role, ConfigurationRequest* config);
  // Replaces the generic defaults with a concrete task's (environment facts 0.5, per-task
  // defaults). Call after RegulatorTask::request.
  static void request_defaults(ConfigurationRequest* config, const Vector& start,
                               const Vector& goal, const Vector& stddev, const Vector& q,
                               const Vector& r, double timeout);
  void configure(Configuration& config) override;

  void start(int test, Vector* state) override;
  void observe(const Vector& state, Observation* obs, int* terminal) const override;
  void evaluate(const Vector& state, const Vector& action, const Vector& next,
                double* reward) const override;
  bool invert(const Observation& obs, Vector* state, double time) const override;
  bool reward_hessian(const Vector& state, const Vector& action, Matrix* hessian) const override;

 protected:
  // Cost of (state without time, action) under the configured functions.
  double regulator_reward(const Vector& state, const Vector& action) const;
  // Timeout or leaving the operating region [min, max].
  int regulator_terminal(const Vector& state) const;
  // Observation and action bounds are published by the concrete task via provide().
  size_t dims() const { return static_cast<size_t>(start_.size()); }
  // Throws ConfigError unless the state has `n` elements (without time) and r has `m`.
  void require_sizes(Eigen::Index n, Eigen::Index m, const std::string& system) const;

  Vector start_, goal_, goal_action_, stddev_, q_, r_, min_, max_, state_scaling_, action_scaling_;
  double timeout_ = 10, smoothing_ = 0.01;
  Cost function_ = Cost::kQuadratic, r_function_ = Cost::kQuadratic;
};

// A regulator of a two-link system (acrobot, two-link manipulator): state
// [angle1, angle2, velocity1, velocity2, time], with both angles wrapped into [-pi, pi) for the
// observation and the reward.
class TwoLinkRegulatorTask : public RegulatorTask {
 public:
  void observe(const Vector& state, Observation* obs, int* terminal) const override;
  void evaluate(const Vector& state, const Vector& action, const Vector& next,
                double* reward) const override;

 protected:
  // RegulatorTask::configure for `actions` torques, then provides the observation bounds
  // [-pi, pi] x [-pi, pi] x [-velocity_max, velocity_max]^2 and the action bounds.
  void configure_two_link(Configuration& config, Eigen::Index actions, const char* system,
                          double velocity1_max, double velocity2_max, const Vector& action_min,
                          const Vector& action_max);

 private:
  static void normalize(const Vector& state, Vector* out);
  const char* system_ = "two-link system";
  mutable Vector scratch_;
};

// Helpers shared by tasks (inline: they run in every observation and reward).
// std::fmod(a, 2pi) with the same bits, without the library call for |a| < 4pi: fmod is a itself
// below 2pi, and a -+ 2pi up to 4pi, where the subtraction is exact (Sterbenz) and only the
// sign of a zero result needs fixing.
inline double fmod_2pi(double angle) {
  const double m = std::fabs(angle);
  if (m < 2 * M_PI) return angle;
  if (m < 4 * M_PI) {
    const double r = angle - std::copysign(2 * M_PI, angle);
    return r == 0 ? std::copysign(0.0, angle) : r;
  }
  return std::fmod(angle, 2 * M_PI);
}
// Angle wrapped into [0, 2pi).
inline double wrap_positive(double angle) {
  double a = fmod_2pi(angle);
  if (a < 0) a += 2 * M_PI;
  if (a >= 2 * M_PI) a -= 2 * M_PI;
  return a;
}
// Angle wrapped into [-pi, pi).
inline double wrap_centered(double angle) { return wrap_positive(angle + M_PI) - M_PI; }
// Distance from upright as the facts define it: fmod(|a|, 2pi), minus 2pi if above pi.
inline double upright_distance(double angle) {
  double a = fmod_2pi(std::fabs(angle));
  if (a > M_PI) a -= 2 * M_PI;
  return a;
}
// Throws NumericError (naming `path`) unless `state` has `n` elements: a task or model was
// combined with the wrong dynamics.
void require_state_size(const Vector& state, Eigen::Index n, const char* system,
                        const std::string& path);

}  // namespace grl
