// predictor/model (manual O.13): learns a transition model from observed transitions, for the
// learned observation models (observation_model/approximated, observation_model/fixed_reward)
// that read the same projector and representation.
//
// update(t) writes [prev_obs, prev_action] -> [next observation (or its change for `differential`
// dimensions), reward, absorbing, (step time)] (layout in
// src/observation_models/transition_encoding.h) with rate 1. finalize() (every episode start)
// ends the batch, so batch learners (projector/sample/* search structures, ANNs) rebuild.
#include "../observation_models/transition_encoding.h"
#include "grl/predictors/predictor.h"
#include "grl/projectors/projector.h"
#include "grl/representations/representation.h"

namespace grl {
namespace {

class ModelPredictor : public LoggedPredictor {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    LoggedPredictor::request(role, config);
    config->push_back(CRP::Vec("differential", "vector.differential", "State dimensions for which to predict deltas",
                               Vector())
                          .system());
    config->push_back(CRP::Vec("wrapping", "vector.wrapping", "Wrapping boundaries", Vector()).system());
    config->push_back(CRP::Obj("projector", "projector.pair", "Projector for transition model (|S|+|A| dimensions)"));
    config->push_back(CRP::Obj("representation", "representation.transition",
                               "Representation for transition model (|S|+2 dimensions)"));
  }

  void configure(Configuration& config) override {
    differential_raw_ = config.get<Vector>("differential");
    wrapping_raw_ = config.get<Vector>("wrapping");
    projector_ = &config.require<Projector>("projector");
    representation_ = &config.require<Representation>("representation");
    LoggedPredictor::configure(config);
  }

  void update(const Transition& t) override {
    log_transition(t);
    const Eigen::Index n = t.prev_obs.size();
    if (differential_.size() != n) {
      differential_ = transition_encoding::per_dimension(differential_raw_, n, "differential", path());
      wrapping_ = transition_encoding::per_dimension(wrapping_raw_, n, "wrapping", path());
    }
    const Eigen::Index outputs = static_cast<Eigen::Index>(representation_->outputs());
    if (outputs != n + 2 && outputs != n + 3) {
      throw ConfigError("the transition representation should have |S|+2 = " + std::to_string(n + 2) +
                            " outputs (or |S|+3 with the step time), found " + std::to_string(outputs),
                        path());
    }
    if (t.obs.size() != n) return;  // no next observation to learn from
    concatenate(t.prev_obs, t.prev_action, &in_);
    projector_->project(in_, &projection_);
    transition_encoding::encode(t.prev_obs, t.obs, t.reward, t.terminal, t.tau, differential_, wrapping_, outputs,
                                &target_);
    representation_->write(projection_, target_, 1.0);
  }

  void finalize() override { representation_->finalize(); }

 private:
  Vector differential_raw_, wrapping_raw_, differential_, wrapping_, in_, target_;
  Projector* projector_ = nullptr;
  Representation* representation_ = nullptr;
  Projection projection_;
};

GRL_REGISTER_TYPE(ModelPredictor, "predictor/model", "Observation model predictor");

}  // namespace
}  // namespace grl
