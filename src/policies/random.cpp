// mapping/policy/random and mapping/policy/discrete/random.
#include "grl/core/text.h"
#include "grl/discretizers/discretizer.h"
#include "grl/policies/policy.h"

namespace grl {
namespace {

class RandomPolicy : public Policy {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Vec("output_min", "vector.action_min", "Lower action limit", Vector()).system());
    config->push_back(CRP::Vec("output_max", "vector.action_max", "Upper action limit", Vector()).system());
  }

  void configure(Configuration& config) override {
    min_ = config.get<Vector>("output_min");
    max_ = config.get<Vector>("output_max");
    if (min_.size() == 0) throw ConfigError("'output_min' is empty: give the action limits", path());
    if (min_.size() != max_.size())
      throw ConfigError("'output_min' and 'output_max' have different sizes", path());
    if ((max_.array() < min_.array()).any())
      throw ConfigError("'output_max' " + text::format_vector(max_) + " is below 'output_min' " +
                            text::format_vector(min_), path());
  }

  void act(double time, const Observation& in, Action* out) override {
    if (out->v.size() != min_.size()) out->v.resize(min_.size());
    for (Eigen::Index i = 0; i < min_.size(); ++i) out->v[i] = rng().uniform(min_[i], max_[i]);
    out->type = ActionType::kExploratory;
  }

 private:
  Vector min_, max_;
};

GRL_REGISTER_TYPE(RandomPolicy, "mapping/policy/random", "Policy that chooses continuous random actions",
                  "policy/random");

class DiscreteRandomPolicy : public Policy {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Obj("discretizer", "discretizer.action", "Action discretizer"));
  }

  void configure(Configuration& config) override { discretizer_ = &config.require<Discretizer>("discretizer"); }

  void act(double time, const Observation& in, Action* out) override {
    const std::vector<Vector>& options = discretizer_->options(in.v);
    if (options.empty()) throw ConfigError("the discretizer offers no actions", path());
    out->v = options[static_cast<size_t>(rng().integer(options.size()))];
    out->type = ActionType::kExploratory;
  }

 private:
  Discretizer* discretizer_ = nullptr;
};

GRL_REGISTER_TYPE(DiscreteRandomPolicy, "mapping/policy/discrete/random",
                  "Policy that chooses discrete random actions", "policy/discrete/random");

}  // namespace
}  // namespace grl
