// Learned observation models (manual M.1, M.3): observation_model/approximated predicts the next
// observation, the reward and termination from a transition representation that predictor/model
// trains on observed transitions; observation_model/fixed_reward predicts only the next
// observation and takes reward and termination from the known task.
//
// The representation's outputs are laid out as transition_encoding.h describes. A prediction fails
// (empty next observation) when
// * the projection is empty (a sample projector without samples),
// * with a sample projector (projector/sample/*), the weighted standard deviation of the
//   neighbours' predicted next observations exceeds stddev_limit times the observation range in
//   some dimension (the neighbours disagree: the model does not know this region), or
// * the predicted observation leaves [observation_min, observation_max] in a dimension without
//   wrapping, or is not finite.
// The step time is 1 with `discrete_time` (the default, as environment/modeled), else
// control_step; control_step 0 takes it from the representation's |S|+3-th output (a semi-MDP
// model learned from the transitions' step times).
#include <cmath>

#include "grl/environments/environment.h"
#include "grl/observation_models/observation_model.h"
#include "grl/projectors/projector.h"
#include "grl/projectors/sample.h"
#include "grl/representations/representation.h"
#include "transition_encoding.h"

namespace grl {
namespace {

class ApproximatedObservationModel : public ObservationModel {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Double("jacobian_step", "Step size for Jacobian estimation", 0.001).range(1e-12, 1e6));
    config->push_back(CRP::Double("control_step", "double.control_step",
                                  "Control step time (0 = estimate using SMDP approximator)", 0.05)
                          .min(0)
                          .system());
    config->push_back(CRP::Vec("differential", "vector.differential", "State dimensions for which to predict deltas",
                               Vector())
                          .system());
    config->push_back(CRP::Vec("wrapping", "vector.wrapping", "Wrapping boundaries", Vector()).system());
    config->push_back(CRP::Vec("observation_min", "vector.observation_min", "Lower limit on observations", Vector())
                          .system());
    config->push_back(CRP::Vec("observation_max", "vector.observation_max", "Upper limit on observations", Vector())
                          .system());
    config->push_back(CRP::Double("stddev_limit", "Maximum standard deviation of acceptable predictions, as fraction of range", 1)
                          .min(0));
    config->push_back(CRP::Obj("projector", "projector.pair", "Projector for transition model (|S|+|A| dimensions)"));
    config->push_back(CRP::Obj("representation", "representation.transition",
                               "Representation for transition model (|S|+2 dimensions)"));
    config->push_back(CRP::Int("discrete_time", "Return a step time of 1 instead of the control step", 1)
                          .range(0, 1));
  }

  void configure(Configuration& config) override {
    jacobian_step_ = config.get<double>("jacobian_step");
    control_step_ = config.get<double>("control_step");
    min_ = config.get<Vector>("observation_min");
    max_ = config.get<Vector>("observation_max");
    n_ = min_.size();
    if (n_ == 0) throw ConfigError("'observation_min' is empty: give the observation limits", path());
    if (max_.size() != n_)
      throw ConfigError("'observation_max' should have " + std::to_string(n_) + " elements", path());
    differential_ = transition_encoding::per_dimension(config.get<Vector>("differential"), n_, "differential", path());
    wrapping_ = transition_encoding::per_dimension(config.get<Vector>("wrapping"), n_, "wrapping", path());
    stddev_limit_ = config.get<double>("stddev_limit");
    projector_ = &config.require<Projector>("projector");
    representation_ = &config.require<Representation>("representation");
    samples_ = dynamic_cast<SampleProjector*>(projector_);
    discrete_time_ = config.get<bool>("discrete_time");
    const Eigen::Index outputs = static_cast<Eigen::Index>(representation_->outputs());
    if (outputs != n_ + 2 && outputs != n_ + 3) {
      throw ConfigError("the transition representation should have |S|+2 = " + std::to_string(n_ + 2) +
                            " outputs (next observation, reward, terminal), or |S|+3 with the step time; found " +
                            std::to_string(outputs),
                        path());
    }
    if (control_step_ == 0 && outputs != n_ + 3) {
      throw ConfigError("control_step 0 estimates the step time, which needs a representation with |S|+3 = " +
                            std::to_string(n_ + 3) + " outputs",
                        path());
    }
  }

  double step(const Observation& obs, const Vector& action, Observation* next, double* reward,
              int* terminal) override {
    if (!predict(obs, action, &next->v)) {
      next->v.resize(0);
      return 0;
    }
    next->u = action;
    *reward = out_[n_];
    *terminal = out_[n_ + 1] > 0.5 ? kAbsorbing : kContinue;
    next->absorbing = *terminal == kAbsorbing;
    return tau();
  }

  double jacobian_step() const override { return jacobian_step_; }

 protected:
  // The next observation (outputs in out_); false if the model cannot predict.
  bool predict(const Observation& obs, const Vector& action, Vector* next) {
    if (obs.v.size() != n_) return false;
    if (in_.size() != n_ + action.size()) in_.resize(n_ + action.size());
    in_.head(n_) = obs.v;
    in_.tail(action.size()) = action;
    projector_->project(in_, &projection_);
    if (projection_.kind == Projection::Kind::kIndex && projection_.indices.empty()) return false;
    representation_->read(projection_, &out_);
    if (samples_ && stddev_limit_ < 1e300 && !agree()) return false;
    transition_encoding::decode(obs.v, out_, differential_, wrapping_, min_, next);
    for (Eigen::Index i = 0; i < n_; ++i) {
      const double x = (*next)[i];
      if (!std::isfinite(x)) return false;
      if (wrapping_[i] == 0 && (x < min_[i] || x > max_[i])) return false;
    }
    return true;
  }

  double tau() const {
    if (control_step_ == 0) return out_[n_ + 2];
    return discrete_time_ ? 1.0 : control_step_;
  }

  // The neighbours' next-observation outputs agree within stddev_limit of the range.
  bool agree() const {
    for (Eigen::Index i = 0; i < n_; ++i) {
      double mean = 0, total = 0;
      for (size_t j = 0; j < projection_.indices.size(); ++j) {
        const double w = projection_.weights.empty() ? 1.0 : projection_.weights[j];
        mean += w * samples_->sample_output(static_cast<size_t>(projection_.indices[j]))[i];
        total += w;
      }
      if (!(total > 0)) return false;
      mean /= total;
      double var = 0;
      for (size_t j = 0; j < projection_.indices.size(); ++j) {
        const double w = projection_.weights.empty() ? 1.0 : projection_.weights[j];
        const double d = samples_->sample_output(static_cast<size_t>(projection_.indices[j]))[i] - mean;
        var += w * d * d;
      }
      var /= total;
      const double limit = stddev_limit_ * (max_[i] - min_[i]);
      if (var > limit * limit) return false;
    }
    return true;
  }

  Eigen::Index n_ = 0;
  double jacobian_step_ = 0.001, control_step_ = 0.05, stddev_limit_ = 1;
  bool discrete_time_ = true;
  Vector min_, max_, differential_, wrapping_, in_, out_;
  Projector* projector_ = nullptr;
  SampleProjector* samples_ = nullptr;
  Representation* representation_ = nullptr;
  Projection projection_;
};

GRL_REGISTER_TYPE(ApproximatedObservationModel, "observation_model/approximated",
                  "Observation model based on observed transitions");

class FixedRewardObservationModel : public ApproximatedObservationModel {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    ApproximatedObservationModel::request(role, config);
    config->push_back(CRP::Obj("task", "task", "Task to perform in the environment"));
  }

  void configure(Configuration& config) override {
    ApproximatedObservationModel::configure(config);
    task_ = &config.require<Task>("task");
  }

  double step(const Observation& obs, const Vector& action, Observation* next, double* reward,
              int* terminal) override {
    if (!predict(obs, action, &next_.v) || !task_->invert(obs, &state_, 0)) {
      next->v.resize(0);
      return 0;
    }
    const double t = tau();
    if (!task_->invert(next_, &next_state_, t)) {
      next->v.resize(0);
      return 0;
    }
    task_->observe(next_state_, next, terminal);
    task_->evaluate(state_, action, next_state_, reward);
    next->u = action;
    return t;
  }

  bool reward_hessian(const Observation& obs, const Vector& action, Matrix* hessian) override {
    if (task_->invert(obs, &state_, 0) && task_->reward_hessian(state_, action, hessian)) return true;
    return ObservationModel::reward_hessian(obs, action, hessian);
  }

 private:
  Task* task_ = nullptr;
  Observation next_;
  Vector state_, next_state_;
};

GRL_REGISTER_TYPE(FixedRewardObservationModel, "observation_model/fixed_reward",
                  "Observation model based on observed transitions but known task");

}  // namespace
}  // namespace grl
