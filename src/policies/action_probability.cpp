// mapping/policy/action_probability (algorithm facts B.5): the representation gives the actor's
// preferences p(s, a_k) of the discrete actions; the policy draws a_k with the softmax probability
// exp(p_k) / sum_j exp(p_j) (computed as exp(p_k - max p) for range safety).
#include <cmath>

#include "grl/discretizers/discretizer.h"
#include "grl/policies/policy.h"
#include "grl/projectors/projector.h"
#include "grl/representations/representation.h"

namespace grl {
namespace {

class ActionProbabilityPolicy : public Policy {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Obj("discretizer", "discretizer.action", "Action discretizer"));
    config->push_back(CRP::Obj("projector", "projector.pair", "Projects observation-action pairs onto representation space"));
    config->push_back(CRP::Obj("representation", "representation.value/action", "Action-probability representation"));
  }

  void configure(Configuration& config) override {
    discretizer_ = &config.require<Discretizer>("discretizer");
    projector_ = &config.require<Projector>("projector");
    representation_ = &config.require<Representation>("representation");
  }

  void act(double time, const Observation& in, Action* out) override {
    const std::vector<Vector>& actions = discretizer_->options(in.v);
    probabilities(in, actions);
    const double r = rng().uniform();
    double cumulative = 0;
    size_t k = actions.size() - 1;
    for (size_t j = 0; j < actions.size(); ++j) {
      cumulative += p_[static_cast<Eigen::Index>(j)];
      if (r < cumulative) {
        k = j;
        break;
      }
    }
    out->v = actions[k];
    out->type = ActionType::kExploratory;
  }

  // The probabilities used by act (for tests and analysis).
  const Vector& probabilities(const Observation& in, const std::vector<Vector>& actions) {
    if (actions.empty()) throw ConfigError("the discretizer offers no actions", path());
    projector_->project(in.v, actions, &projections_);
    const Eigen::Index n = static_cast<Eigen::Index>(actions.size());
    if (p_.size() != n) p_.resize(n);
    for (Eigen::Index k = 0; k < n; ++k)
      p_[k] = representation_->value(projections_[static_cast<size_t>(k)]);
    const double top = p_.maxCoeff();
    if (!std::isfinite(top)) {
      throw NumericError(path(), "action preferences are not finite (" + std::to_string(top) + ")");
    }
    p_ = (p_.array() - top).exp();
    p_ /= p_.sum();
    return p_;
  }

 private:
  Discretizer* discretizer_ = nullptr;
  Projector* projector_ = nullptr;
  Representation* representation_ = nullptr;
  std::vector<Projection> projections_;
  Vector p_;
};

GRL_REGISTER_TYPE(ActionProbabilityPolicy, "mapping/policy/action_probability",
                  "Policy based on an action-probability representation",
                  "mapping/policy/discrete/action_probability", "policy/action_probability");

}  // namespace
}  // namespace grl
