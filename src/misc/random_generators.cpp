// random_generator/uniform, normal, ornstein_uhlenbeck and uniform_integer: draw from the
// object's own stream.
#include "grl/misc/random_generator.h"

namespace grl {
namespace {

class UniformGenerator : public RandomGenerator {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Double("lower", "Lower bound of an interval", 0.0));
    config->push_back(CRP::Double("upper", "Upper bound of an interval", 1.0));
  }
  void configure(Configuration& config) override {
    lower_ = config.get<double>("lower");
    upper_ = config.get<double>("upper");
    if (upper_ < lower_) throw ConfigError("'upper' is below 'lower'", path());
  }
  double get() override { return rng().uniform(lower_, upper_); }

 private:
  double lower_ = 0, upper_ = 1;
};

GRL_REGISTER_TYPE(UniformGenerator, "random_generator/uniform", "Uniform Random generator");

class NormalGenerator : public RandomGenerator {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Double("mu", "Mean", 0.0));
    config->push_back(CRP::Double("sigma", "Standard deviation", 1.0).min(0));
  }
  void configure(Configuration& config) override {
    mu_ = config.get<double>("mu");
    sigma_ = config.get<double>("sigma");
  }
  double get() override { return rng().normal(mu_, sigma_); }

 private:
  double mu_ = 0, sigma_ = 1;
};

GRL_REGISTER_TYPE(NormalGenerator, "random_generator/normal", "Normal Random generator");

// x <- x + theta (center - x) + sigma N(0, 1) at every get(); x starts at center and returns there
// at every reset.
class OrnsteinUhlenbeckGenerator : public RandomGenerator {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Double("center", "Attraction point", 0.0).range(-kInf, kInf));
    config->push_back(CRP::Double("theta", "Theta", 0.15).range(0, 1));
    config->push_back(CRP::Double("sigma", "Sigma", 0.3).min(0));
  }
  void configure(Configuration& config) override {
    center_ = config.get<double>("center");
    theta_ = config.get<double>("theta");
    sigma_ = config.get<double>("sigma");
    x_ = center_;
  }
  void reconfigure(const Configuration& config) override {
    if (config.get<std::string>("action", "") == "reset") x_ = center_;
  }
  double get() override {
    x_ += theta_ * (center_ - x_) + sigma_ * rng().normal();
    return x_;
  }

 private:
  double center_ = 0, theta_ = 0.15, sigma_ = 0.3, x_ = 0;
};

GRL_REGISTER_TYPE(OrnsteinUhlenbeckGenerator, "random_generator/ornstein_uhlenbeck", "Ornstein-Uhlenbeck Random generator");

// Integers 0, 1, ..., ma - 1, each with probability 1/ma (returned as doubles).
class UniformIntegerGenerator : public RandomGenerator {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("ma", "Upper bound of an interval [0, ma)", 2).min(1));
  }
  void configure(Configuration& config) override { ma_ = config.get<size_t>("ma"); }
  double get() override { return static_cast<double>(rng().integer(ma_)); }

 private:
  uint64_t ma_ = 2;
};

GRL_REGISTER_TYPE(UniformIntegerGenerator, "random_generator/uniform_integer", "Uniform Integer Random generator");

}  // namespace
}  // namespace grl
