// discretizer/policy: a single option, the action a policy suggests at the point (e.g. to let a
// value-based policy consider a controller's action).
#include "grl/discretizers/discretizer.h"
#include "grl/policies/policy.h"

namespace grl {
namespace {

class PolicyDiscretizer : public Discretizer {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Obj("policy", "mapping/policy", "Policy whose action to return"));
  }

  void configure(Configuration& config) override {
    policy_ = &config.require<Policy>("policy");
    options_.resize(1);
  }

  const std::vector<Vector>& options(const Vector& point) override {
    obs_.v = point;
    policy_->act(1.0, obs_, &action_);
    options_[0] = action_.v;
    return options_;
  }
  size_t size() const override { return 1; }
  size_t discretize(const Vector& v) const override { return 0; }

 private:
  Policy* policy_ = nullptr;
  Observation obs_;
  Action action_;
  std::vector<Vector> options_;
};

GRL_REGISTER_TYPE(PolicyDiscretizer, "discretizer/policy", "Returns the action suggested by a policy");

}  // namespace
}  // namespace grl
