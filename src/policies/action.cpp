// mapping/policy/action and mapping/policy/action_probability (algorithm facts B.5): the policies
// of the actor-critic predictors.
//
//   action:             a = clip(u(s) + n, output_min, output_max), u(s) the actor's output and
//                       n_i ~ N(0, sigma_i) (no noise where sigma_i = 0)
//   action_probability: P(a_k | s) proportional to exp(p(s, a_k)) over the discretized actions,
//                       p the actor's preferences
#include <cmath>

#include "grl/core/text.h"
#include "grl/discretizers/discretizer.h"
#include "grl/policies/policy.h"
#include "grl/projectors/projector.h"
#include "grl/representations/representation.h"

namespace grl {
namespace {

class ActionPolicy : public Policy {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(
        CRP::Vec("sigma", "Standard deviation of exploration distribution", Vector()));
    config->push_back(
        CRP::Vec("output_min", "vector.action_min", "Lower limit on outputs", Vector()).system());
    config->push_back(
        CRP::Vec("output_max", "vector.action_max", "Upper limit on outputs", Vector()).system());
    config->push_back(CRP::Obj("projector", "projector.observation",
                               "Projects observations onto representation space"));
    config->push_back(CRP::Obj("representation", "representation.action", "Action representation"));
  }

  void configure(Configuration& config) override {
    sigma_ = config.get<Vector>("sigma");
    min_ = config.get<Vector>("output_min");
    max_ = config.get<Vector>("output_max");
    projector_ = &config.require<Projector>("projector");
    representation_ = &config.require<Representation>("representation");
    if (min_.size() != max_.size())
      throw ConfigError("'output_min' and 'output_max' have different sizes", path());
    if ((max_.array() < min_.array()).any())
      throw ConfigError("'output_max' " + text::format_vector(max_) + " is below 'output_min' " +
                            text::format_vector(min_),
                        path());
    if (min_.size() > 0 && static_cast<size_t>(min_.size()) != representation_->outputs()) {
      throw ConfigError("the representation has " + std::to_string(representation_->outputs()) +
                            " outputs but 'output_min' has " + std::to_string(min_.size()) +
                            " elements",
                        path());
    }
    if (sigma_.size() > 1 && static_cast<size_t>(sigma_.size()) != representation_->outputs())
      throw ConfigError(
          "'sigma' should have 1 or " + std::to_string(representation_->outputs()) + " elements",
          path());
    if ((sigma_.array() < 0).any()) throw ConfigError("'sigma' must not be negative", path());
  }

  void act(double time, const Observation& in, Action* out) override {
    projector_->project(in.v, &p_);
    representation_->read(p_, &out->v);
    bool noisy = false;
    for (Eigen::Index i = 0; i < out->v.size(); ++i) {
      const double s = sigma_.size() == 0 ? 0 : sigma_.size() == 1 ? sigma_[0] : sigma_[i];
      if (s != 0) {
        out->v[i] += rng().normal(0, s);
        noisy = true;
      }
      if (i < min_.size()) out->v[i] = std::clamp(out->v[i], min_[i], max_[i]);
    }
    out->type = noisy ? ActionType::kExploratory : ActionType::kGreedy;
  }

 private:
  Vector sigma_, min_, max_;
  Projector* projector_ = nullptr;
  Representation* representation_ = nullptr;
  Projection p_;
};

GRL_REGISTER_TYPE(ActionPolicy, "mapping/policy/action",
                  "Policy based on a direct action representation", "policy/action");

class ActionProbabilityPolicy : public Policy {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Obj("discretizer", "discretizer", "Action discretizer"));
    config->push_back(CRP::Obj("projector", "projector",
                               "Projects observation-action pairs onto representation space"));
    config->push_back(
        CRP::Obj("representation", "representation", "Action-probability representation"));
  }

  void configure(Configuration& config) override {
    discretizer_ = &config.require<Discretizer>("discretizer");
    projector_ = &config.require<Projector>("projector");
    representation_ = &config.require<Representation>("representation");
  }

  void act(double time, const Observation& in, Action* out) override {
    const std::vector<Vector>& actions = discretizer_->options(in.v);
    projector_->project(in.v, actions, &projections_);
    const Eigen::Index n = static_cast<Eigen::Index>(actions.size());
    if (p_.size() != n) p_.resize(n);
    for (Eigen::Index k = 0; k < n; ++k)
      p_[k] = representation_->value(projections_[static_cast<size_t>(k)]);
    p_ = (p_.array() - p_.maxCoeff()).exp();
    double r = rng().uniform() * p_.sum();
    Eigen::Index k = 0;
    for (; k < n - 1; ++k) {
      r -= p_[k];
      if (r < 0) break;
    }
    out->v = actions[static_cast<size_t>(k)];
    out->type = ActionType::kExploratory;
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
