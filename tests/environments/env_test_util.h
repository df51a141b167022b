// Helpers for the environment tests: building a modeled environment from YAML, an independent
// RK4 integrator, and episode runners.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "grl/environments/environment.h"
#include "support/test_util.h"

namespace grl::testing {

using Deriv = std::function<std::vector<double>(const std::vector<double>&)>;

// One classic RK4 step of size h, written independently of model/dynamical.
inline std::vector<double> rk4_step(const Deriv& f, const std::vector<double>& x, double h) {
  auto axpy = [](const std::vector<double>& a, const std::vector<double>& k, double s) {
    std::vector<double> r(a.size());
    for (size_t i = 0; i < a.size(); ++i) r[i] = a[i] + s * k[i];
    return r;
  };
  const std::vector<double> k1 = f(x), k2 = f(axpy(x, k1, h / 2)), k3 = f(axpy(x, k2, h / 2)),
                            k4 = f(axpy(x, k3, h));
  std::vector<double> r(x.size());
  for (size_t i = 0; i < x.size(); ++i)
    r[i] = x[i] + h * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]) / 6;
  return r;
}

inline Vector to_vector(const std::vector<double>& v) {
  return Eigen::Map<const Vector>(v.data(), static_cast<Eigen::Index>(v.size()));
}
inline std::vector<double> to_std(const Vector& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

// A YAML document with a top-level `environment: {type: environment/modeled, ...}`.
inline std::string modeled(const std::string& model, const std::string& task) {
  return "environment:\n  type: environment/modeled\n  model:\n" + model + "  task:\n" + task;
}
inline std::string dynamical(const std::string& dynamics, double step = 0.05, int substeps = 5) {
  return "    type: model/dynamical\n    control_step: " + std::to_string(step) +
         "\n    integration_steps: " + std::to_string(substeps) +
         "\n    dynamics:\n      type: " + dynamics + "\n";
}

// Derivative of the dynamics at `state` through the component.
inline Vector derivative(const Dynamics& d, const Vector& state, const Vector& action) {
  Vector xd = Vector::Zero(state.size());
  d.eval(state, action, &xd);
  return xd;
}

struct EpisodeResult {
  int steps = 0;
  int terminal = 0;
  double reward = 0;
  Observation last;
};

// Runs one episode with `policy(obs) -> action`, at most `max_steps` steps.
inline EpisodeResult run_episode(Environment* env, int test,
                                 const std::function<Vector(const Observation&)>& policy,
                                 int max_steps = 100000) {
  EpisodeResult r;
  Observation obs;
  env->start(test, &obs);
  int terminal = kContinue;
  while (terminal == kContinue && r.steps < max_steps) {
    double reward = 0;
    env->step(policy(obs), &obs, &reward, &terminal);
    r.reward += reward;
    ++r.steps;
  }
  r.terminal = terminal;
  r.last = obs;
  return r;
}

inline Vector constant(std::initializer_list<double> v) {
  Vector out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out[i++] = x;
  return out;
}

inline Vector provided(const ConfigTree& tree, const std::string& path) {
  const Value* v = tree.value(path);
  EXPECT_NE(v, nullptr) << path;
  if (v == nullptr) return Vector();
  if (const Vector* vec = std::get_if<Vector>(v)) return *vec;
  if (const double* d = std::get_if<double>(v)) return Vector::Constant(1, *d);
  if (const int64_t* i = std::get_if<int64_t>(v))
    return Vector::Constant(1, static_cast<double>(*i));
  ADD_FAILURE() << path << " is not numeric";
  return Vector();
}

}  // namespace grl::testing
