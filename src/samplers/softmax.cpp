// sampler/softmax (algorithm facts B.6): Gibbs/Boltzmann sampling at temperature tau,
//   p_a = exp(v_a / tau - c) / sum_b exp(v_b / tau - c),   c = max_b v_b / tau,
// with entries at or below c - 100 given probability 0. Every choice is labelled exploratory.
#include <cmath>

#include "grl/samplers/sampler.h"

namespace grl {
namespace {

class SoftmaxSampler : public Sampler {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Double("tau", "Temperature of Boltzmann distribution", 1.0).min(0).online());
  }

  void configure(Configuration& config) override { set_tau(config.get<double>("tau")); }

  void reconfigure(const Configuration& config) override {
    if (config.has("tau")) set_tau(config.get<double>("tau"));
  }

  size_t sample(double time, const Vector& values, ActionType* type) override {
    distribution(values, &dist_);
    *type = ActionType::kExploratory;
    const double r = rng().uniform();
    double cumulative = 0;
    Eigen::Index last = 0;
    for (Eigen::Index k = 0; k < dist_.size(); ++k) {
      if (dist_[k] <= 0) continue;
      cumulative += dist_[k];
      last = k;
      if (r < cumulative) return static_cast<size_t>(k);
    }
    return static_cast<size_t>(last);  // rounding: the last possible entry
  }

  void distribution(const Vector& values, Vector* dist) const override {
    const Eigen::Index n = values.size();
    if (dist->size() != n) dist->resize(n);
    if (n == 0) return;
    const double c = values.maxCoeff() / tau_;
    double sum = 0;
    for (Eigen::Index k = 0; k < n; ++k) {
      const double x = values[k] / tau_;
      const double p = x <= c - 100 ? 0.0 : std::exp(x - c);
      (*dist)[k] = p;
      sum += p;
    }
    *dist /= sum;
  }

 private:
  void set_tau(double tau) {
    if (!(tau > 0)) throw ConfigError("'tau' must be positive, found " + std::to_string(tau), path());
    tau_ = tau;
  }

  double tau_ = 1;
  Vector dist_;
};

GRL_REGISTER_TYPE(SoftmaxSampler, "sampler/softmax", "Softmax (Gibbs/Boltzmann) sampler");

}  // namespace
}  // namespace grl
