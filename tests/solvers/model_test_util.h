// Helpers for the model-based tests: an independent pendulum simulation (environment facts 1:
// RK4, 5 sub-steps of a 0.03 s control step, voltage clipped to +-3), components built by hand
// with pointers to other objects, and a probe state-feedback policy that records what a solver
// gives it.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "grl/core/configurable.h"
#include "grl/policies/policy.h"

namespace grl::testing {

// Pendulum state [theta, omega] (theta = 0 upright) after one control step with voltage u.
inline void pendulum_step(const double x[2], double u, double out[2]) {
  const double J = 0.000191, m = 0.055, g = 9.81, l = 0.042, b = 0.000003, K = 0.0536, R = 9.5;
  u = std::clamp(u, -3.0, 3.0);
  auto f = [&](const double s[2], double d[2]) {
    d[0] = s[1];
    d[1] = (m * g * l * std::sin(s[0]) - b * s[1] - K * K / R * s[1] + K / R * u) / J;
  };
  double s[2] = {x[0], x[1]};
  const double h = 0.03 / 5;
  for (int i = 0; i < 5; ++i) {
    double k1[2], k2[2], k3[2], k4[2], t[2];
    f(s, k1);
    for (int j = 0; j < 2; ++j) t[j] = s[j] + h / 2 * k1[j];
    f(t, k2);
    for (int j = 0; j < 2; ++j) t[j] = s[j] + h / 2 * k2[j];
    f(t, k3);
    for (int j = 0; j < 2; ++j) t[j] = s[j] + h * k3[j];
    f(t, k4);
    for (int j = 0; j < 2; ++j) s[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
  }
  out[0] = s[0];
  out[1] = s[1];
}

// Builds a registered component from explicit values (objects as pointers); every parameter not
// given takes its declared default.
template <class T>
std::unique_ptr<T> build_by_hand(const std::string& type, const Configuration& values, const std::string& path = "x") {
  const TypeInfo& info = Registry::instance().resolve(type);
  Configuration config;
  for (const ParamSpec& p : info.request()) {
    if (p.provided()) continue;
    const Value* v = values.find(p.name);
    config.set(p.name, v ? *v : p.default_value);
  }
  config.set_path(path);
  std::unique_ptr<Configurable> object = info.create();
  object->attach(&info, path, "", 1);
  object->set_configuration(config);
  object->configure(config);
  T* t = dynamic_cast<T*>(object.get());
  if (t == nullptr) throw std::runtime_error(type + " is not of the requested kind");
  object.release();
  return std::unique_ptr<T>(t);
}

// Records the operating point and gains a solver sets; acts as u = clip(u0 + L (x0 - x)).
class ProbeStateFeedback : public StateFeedbackPolicy {
 public:
  size_t size() const override { return static_cast<size_t>(gains.size()); }
  Vector params() const override { return Eigen::Map<const Vector>(gains.data(), gains.size()); }
  void set_params(const Vector& p) override { gains = Eigen::Map<const Matrix>(p.data(), gains.rows(), gains.cols()); }
  void set_operating_point(const Vector& state, const Vector& action, const Matrix& g) override {
    x0 = state;
    u0 = action;
    gains = g;
    ++calls;
  }
  void act(double time, const Observation& in, Action* out) override {
    out->v = (u0 + gains * (x0 - in.v)).cwiseMax(-3).cwiseMin(3);
  }
  Vector x0, u0;
  Matrix gains;
  int calls = 0;
};

}  // namespace grl::testing
