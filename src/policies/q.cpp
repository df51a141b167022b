// mapping/policy/value/q (algorithm facts B.6): reads Q(s, a) for every discrete action and lets
// a sampler choose.
#include "grl/discretizers/discretizer.h"
#include "grl/policies/policy.h"
#include "grl/projectors/projector.h"
#include "grl/representations/representation.h"
#include "grl/samplers/sampler.h"

namespace grl {
namespace {

class QPolicy : public ValuePolicy {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Obj("discretizer", "discretizer.action", "Action discretizer"));
    config->push_back(CRP::Obj("projector", "projector.pair", "Projects observation-action pairs onto representation space"));
    config->push_back(CRP::Obj("representation", "representation.value/action", "Action-value representation"));
    config->push_back(CRP::Obj("sampler", "sampler", "Samples actions from action-values"));
  }

  void configure(Configuration& config) override {
    discretizer_ = &config.require<Discretizer>("discretizer");
    projector_ = &config.require<Projector>("projector");
    representation_ = &config.require<Representation>("representation");
    sampler_ = &config.require<Sampler>("sampler");
  }

  void values(const Observation& in, Vector* out) override {
    const std::vector<Vector>& actions = discretizer_->options(in.v);
    projector_->project(in.v, actions, &projections_);
    if (out->size() != static_cast<Eigen::Index>(actions.size()))
      out->resize(static_cast<Eigen::Index>(actions.size()));
    for (size_t k = 0; k < actions.size(); ++k)
      (*out)[static_cast<Eigen::Index>(k)] = representation_->value(projections_[k]);
  }

  void distribution(const Observation& in, Vector* out) override {
    values(in, &values_);
    sampler_->distribution(values_, out);
  }

  const std::vector<Vector>& actions(const Observation& in) override {
    return discretizer_->options(in.v);
  }

  void act(double time, const Observation& in, Action* out) override {
    values(in, &values_);
    const std::vector<Vector>& actions = discretizer_->options(in.v);
    ActionType type = ActionType::kUndefined;
    const size_t k = sampler_->sample(time, values_, &type);
    out->v = actions[k];
    out->type = type;
  }

 private:
  Discretizer* discretizer_ = nullptr;
  Projector* projector_ = nullptr;
  Representation* representation_ = nullptr;
  Sampler* sampler_ = nullptr;
  std::vector<Projection> projections_;
  Vector values_;
};

GRL_REGISTER_TYPE(QPolicy, "mapping/policy/value/q", "Q-value based policy",
                  "mapping/policy/discrete/value/q", "mapping/policy/discrete/q", "policy/discrete/q",
                  "policy/discrete/value/q", "policy/q");

}  // namespace
}  // namespace grl
