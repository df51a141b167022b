// mapping/multisine: a smooth random function, the usual target of experiment/approx_test.
//
//   y_o(x) = sum_{k < sines} a_ok sin(2 pi sum_i f_oki x_i + phi_ok)
//
// with amplitudes a_ok ~ U(0, 1) / sines, frequencies f_oki ~ U(0, 1) (cycles per unit of input)
// and phases phi_ok ~ U(0, 2 pi), drawn from this object's random stream when it is configured and
// again at every reset (so each run has its own function, reproducible from the seed).
#include <cmath>

#include "grl/policies/policy.h"

namespace grl {
namespace {

class MultisineMapping : public Mapping {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("inputs", "Number of input dimensions", 1).min(1));
    config->push_back(CRP::Int("outputs", "Number of output dimensions", 1).min(1));
    config->push_back(CRP::Int("sines", "Number of sines", 1).min(1));
  }

  void configure(Configuration& config) override {
    inputs_ = config.get<int>("inputs");
    outputs_ = config.get<int>("outputs");
    sines_ = config.get<int>("sines");
    draw();
  }

  void reconfigure(const Configuration& config) override {
    if (config.get<std::string>("action", "") == "reset") draw();
  }

  double read(const Vector& input, Vector* result) override {
    if (input.size() != inputs_) {
      throw ConfigError("mapping/multisine expects " + std::to_string(inputs_) + " inputs, found " +
                            std::to_string(input.size()),
                        path());
    }
    if (result->size() != outputs_) result->resize(outputs_);
    for (int o = 0; o < outputs_; ++o) {
      double y = 0;
      for (int k = 0; k < sines_; ++k) {
        const int s = o * sines_ + k;
        double arg = phase_[s];
        for (int i = 0; i < inputs_; ++i) arg += 2 * M_PI * frequency_(s, i) * input[i];
        y += amplitude_[s] * std::sin(arg);
      }
      (*result)[o] = y;
    }
    return (*result)[0];
  }

 private:
  void draw() {
    const int n = outputs_ * sines_;
    amplitude_.resize(n);
    phase_.resize(n);
    frequency_.resize(n, inputs_);
    for (int s = 0; s < n; ++s) {
      amplitude_[s] = rng().uniform() / sines_;
      for (int i = 0; i < inputs_; ++i) frequency_(s, i) = rng().uniform();
      phase_[s] = rng().uniform(0, 2 * M_PI);
    }
  }

  int inputs_ = 1, outputs_ = 1, sines_ = 1;
  Vector amplitude_, phase_;
  Matrix frequency_;
};

GRL_REGISTER_TYPE(MultisineMapping, "mapping/multisine", "Sum of sines mapping");

}  // namespace
}  // namespace grl
