// mapping/policy/value/v: chooses among discrete actions by a one-step lookahead through an
// observation model and a state-value function:
//
//   value(a) = r + gamma^tau V(s')      (just r when s' is absorbing)
//
// where (s', r, tau) is the model's prediction for action a. An action whose outcome the model
// cannot predict (empty prediction) gets value 0.
#include <cmath>

#include "grl/discretizers/discretizer.h"
#include "grl/environments/observation_model.h"
#include "grl/policies/policy.h"
#include "grl/projectors/projector.h"
#include "grl/representations/representation.h"
#include "grl/samplers/sampler.h"

namespace grl {
namespace {

class VPolicy : public ValuePolicy {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Double("gamma", "Discount rate", 0.97).range(0, 1));
    config->push_back(CRP::Obj("discretizer", "discretizer.action", "Action discretizer"));
    config->push_back(CRP::Obj("model", "observation_model", "Observation model"));
    config->push_back(CRP::Obj("projector", "projector.observation", "Projects observations onto representation space"));
    config->push_back(CRP::Obj("representation", "representation.value/state", "State-value representation"));
    config->push_back(CRP::Obj("sampler", "sampler", "Samples actions from state-values"));
  }

  void configure(Configuration& config) override {
    gamma_ = config.get<double>("gamma");
    discretizer_ = &config.require<Discretizer>("discretizer");
    model_ = &config.require<ObservationModel>("model");
    projector_ = &config.require<Projector>("projector");
    representation_ = &config.require<Representation>("representation");
    sampler_ = &config.require<Sampler>("sampler");
  }

  void values(const Observation& in, Vector* out) override {
    const std::vector<Vector>& actions = discretizer_->options(in.v);
    const Eigen::Index n = static_cast<Eigen::Index>(actions.size());
    if (out->size() != n) out->resize(n);
    for (Eigen::Index k = 0; k < n; ++k) {
      double reward = 0;
      int terminal = 0;
      const double tau = model_->step(in, actions[static_cast<size_t>(k)], &next_, &reward, &terminal);
      if (next_.v.size() == 0) {
        (*out)[k] = 0;
        continue;
      }
      double v = reward;
      if (terminal != 2) {
        projector_->project(next_.v, &projection_);
        v += (tau == 1 ? gamma_ : std::pow(gamma_, tau)) * representation_->value(projection_);
      }
      (*out)[k] = v;
    }
  }

  void distribution(const Observation& in, Vector* out) override {
    values(in, &values_);
    sampler_->distribution(values_, out);
  }

  const std::vector<Vector>& actions(const Observation& in) override { return discretizer_->options(in.v); }

  void act(double time, const Observation& in, Action* out) override {
    values(in, &values_);
    const std::vector<Vector>& actions = discretizer_->options(in.v);
    ActionType type = ActionType::kUndefined;
    const size_t k = sampler_->sample(time, values_, &type);
    out->v = actions[k];
    out->type = type;
  }

 private:
  double gamma_ = 0.97;
  Discretizer* discretizer_ = nullptr;
  ObservationModel* model_ = nullptr;
  Projector* projector_ = nullptr;
  Representation* representation_ = nullptr;
  Sampler* sampler_ = nullptr;
  Observation next_;
  Projection projection_;
  Vector values_;
};

GRL_REGISTER_TYPE(VPolicy, "mapping/policy/value/v", "State-value based policy",
                  "mapping/policy/discrete/value/v", "policy/discrete/v");

}  // namespace
}  // namespace grl
