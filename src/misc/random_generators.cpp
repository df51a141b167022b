// random_generator/uniform and random_generator/normal: draw from the object's own stream.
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

}  // namespace
}  // namespace grl
