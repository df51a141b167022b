// Environment wrappers: environment/pre/noise (Gaussian sensor and actuator noise) and
// environment/pre/shaping (potential-based reward shaping, Ng et al. 1999).
#include <cmath>

#include "grl/core/component.h"
#include "grl/core/text.h"
#include "grl/environments/environment.h"
#include "grl/policies/policy.h"

namespace grl {
namespace {

// Standard deviations: empty = none, one element = the same for every dimension.
Vector noise_for(const Vector& stddev, Eigen::Index n, const char* what, const std::string& path) {
  if (stddev.size() == 0) return Vector::Zero(n);
  if (stddev.size() == 1) return Vector::Constant(n, stddev[0]);
  if (stddev.size() != n) {
    throw ConfigError(std::string("'") + what + "' should have 1 or " + std::to_string(n) +
                          " elements, found " + text::format_vector(stddev),
                      path);
  }
  return stddev;
}

class NoiseEnvironment : public Environment {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Obj("environment", "environment", "Environment to inject noise into"));
    config->push_back(
        CRP::Vec("sensor_noise", "Additive sensor noise standard deviation", Vector()));
    config->push_back(
        CRP::Vec("actuator_noise", "Additive actuator noise standard deviation", Vector()));
  }

  void configure(Configuration& config) override {
    env_ = &config.require<Environment>("environment");
    sensor_ = config.get<Vector>("sensor_noise");
    actuator_ = config.get<Vector>("actuator_noise");
    if ((sensor_.array() < 0).any() || (actuator_.array() < 0).any())
      throw ConfigError("noise standard deviations must not be negative", path());
  }

  void start(int test, Observation* obs) override {
    env_->start(test, obs);
    sensor_std_ = noise_for(sensor_, obs->v.size(), "sensor_noise", path());
    add_noise(sensor_std_, &obs->v);
  }

  double step(const Vector& action, Observation* obs, double* reward, int* terminal) override {
    if (actuator_std_.size() != action.size())
      actuator_std_ = noise_for(actuator_, action.size(), "actuator_noise", path());
    noisy_action_ = action;
    add_noise(actuator_std_, &noisy_action_);
    const double tau = env_->step(noisy_action_, obs, reward, terminal);
    if (obs->v.size() == sensor_std_.size()) add_noise(sensor_std_, &obs->v);
    return tau;
  }

  void report(std::ostream& os) const override { env_->report(os); }
  void report_columns(std::vector<std::string>* names) const override { env_->report_columns(names); }

 private:
  void add_noise(const Vector& stddev, Vector* v) {
    for (Eigen::Index i = 0; i < v->size(); ++i)
      if (stddev[i] > 0) (*v)[i] += rng().normal(0, stddev[i]);
  }

  Environment* env_ = nullptr;
  Vector sensor_, actuator_, sensor_std_, actuator_std_, noisy_action_;
};

GRL_REGISTER_TYPE(NoiseEnvironment, "environment/pre/noise", "Injects noise into an environment");

// reward' = reward + gamma^tau * Phi(obs') - Phi(obs), with Phi = 0 at absorbing states so that
// the optimal policy is unchanged.
class ShapingEnvironment : public Environment {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(
        CRP::Obj("environment", "environment", "Environment to add reward shaping to"));
    config->push_back(CRP::Obj("shaping_function", "mapping", "Potential function over states"));
    config->push_back(CRP::Double("gamma", "Discount factor", 0.97).range(0, 1));
  }

  void configure(Configuration& config) override {
    env_ = &config.require<Environment>("environment");
    potential_ = &config.require<Mapping>("shaping_function");
    gamma_ = config.get<double>("gamma");
  }

  void start(int test, Observation* obs) override {
    env_->start(test, obs);
    phi_ = potential_->read(obs->v, &out_);
  }

  double step(const Vector& action, Observation* obs, double* reward, int* terminal) override {
    const double tau = env_->step(action, obs, reward, terminal);
    const double phi_next = *terminal == kAbsorbing ? 0.0 : potential_->read(obs->v, &out_);
    *reward += std::pow(gamma_, tau) * phi_next - phi_;
    phi_ = phi_next;
    return tau;
  }

  void report(std::ostream& os) const override { env_->report(os); }
  void report_columns(std::vector<std::string>* names) const override { env_->report_columns(names); }

 private:
  Environment* env_ = nullptr;
  Mapping* potential_ = nullptr;
  double gamma_ = 0.97, phi_ = 0;
  Vector out_;
};

GRL_REGISTER_TYPE(ShapingEnvironment, "environment/pre/shaping",
                  "Adds reward shaping to an environment");

}  // namespace
}  // namespace grl
