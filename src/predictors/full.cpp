// predictor/full/qi and predictor/full/vi (manual O.9, O.10): deterministic model-based value
// iteration. A backup at observation s goes through the observation model for every discrete
// action a: (s', r, tau) = model(s, a) and
//   qi:  Q(s, a) <- r + gamma^tau max_a' Q(s', a')         (just r when s' is absorbing)
//   vi:  V(s)    <- max_a [r + gamma^tau V(s')]
// written with rate 1 (Gauss-Seidel: later backups see earlier writes). An action whose outcome
// the model cannot predict is skipped. update(transition) backs up at the transition's first
// observation (real-time dynamic programming); solver/vi sweeps backup() over a state grid.
#include <cmath>

#include "grl/discretizers/discretizer.h"
#include "grl/observation_models/observation_model.h"
#include "grl/predictors/full.h"
#include "grl/projectors/projector.h"
#include "grl/representations/representation.h"

namespace grl {
namespace {

inline double power(double base, double tau) { return tau == 1 ? base : std::pow(base, tau); }

class FullPredictorBase : public FullPredictor {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    LoggedPredictor::request(role, config);
    config->push_back(CRP::Double("gamma", "Discount rate", 0.97).range(0, 1));
    config->push_back(CRP::Obj("model", "observation_model", "Observation model used for planning"));
    config->push_back(CRP::Obj("discretizer", "discretizer.action", "Action discretizer"));
  }

  void configure(Configuration& config) override {
    gamma_ = config.get<double>("gamma");
    model_ = &config.require<ObservationModel>("model");
    discretizer_ = &config.require<Discretizer>("discretizer");
    projector_ = &config.require<Projector>("projector");
    representation_ = &config.require<Representation>("representation");
    LoggedPredictor::configure(config);
  }

  void update(const Transition& t) override {
    log_transition(t);
    backup(t.prev_obs);
  }

 protected:
  double gamma_ = 0.97;
  ObservationModel* model_ = nullptr;
  Discretizer* discretizer_ = nullptr;
  Projector* projector_ = nullptr;
  Representation* representation_ = nullptr;
  Observation obs_, next_;
  std::vector<Projection> projections_;
  Projection projection_;
  Vector target_ = Vector::Zero(1);
  std::vector<Vector> actions_;
};

class QiPredictor : public FullPredictorBase {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    FullPredictorBase::request(role, config);
    config->push_back(CRP::Obj("projector", "projector.pair", "Projects observation-action pairs onto representation space"));
    config->push_back(CRP::Obj("representation", "representation.value/action", "Action-value function representation"));
  }

  double backup(const Vector& obs) override {
    obs_.v = obs;
    actions_ = discretizer_->options(obs);  // a copy: the next call may change the options
    const std::vector<Vector>& actions = actions_;
    double change = 0;
    for (size_t k = 0; k < actions.size(); ++k) {
      double reward = 0;
      int terminal = 0;
      const double tau = model_->step(obs_, actions[k], &next_, &reward, &terminal);
      if (next_.v.size() == 0) continue;
      double target = reward;
      if (terminal != 2) {
        const std::vector<Vector>& next_actions = discretizer_->options(next_.v);
        projector_->project(next_.v, next_actions, &projections_);
        double best = -kInf;
        for (size_t j = 0; j < next_actions.size(); ++j)
          best = std::max(best, representation_->value(projections_[j]));
        target += power(gamma_, tau) * best;
      }
      concatenate(obs, actions[k], &in_);
      projector_->project(in_, &projection_);
      const double old = representation_->value(projection_);
      target_[0] = target;
      representation_->write(projection_, target_, 1.0);
      change = std::max(change, std::fabs(target - old));
    }
    return change;
  }

 private:
  Vector in_;
};

GRL_REGISTER_TYPE(QiPredictor, "predictor/full/qi", "Deterministic model-based action-value function predictor");

class ViPredictor : public FullPredictorBase {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    FullPredictorBase::request(role, config);
    config->push_back(CRP::Obj("projector", "projector.observation", "Projects observations onto representation space"));
    config->push_back(CRP::Obj("representation", "representation.value/state", "State-value function representation"));
  }

  double backup(const Vector& obs) override {
    obs_.v = obs;
    const std::vector<Vector>& actions = discretizer_->options(obs);
    double best = -kInf;
    for (size_t k = 0; k < actions.size(); ++k) {
      double reward = 0;
      int terminal = 0;
      const double tau = model_->step(obs_, actions[k], &next_, &reward, &terminal);
      if (next_.v.size() == 0) continue;
      double target = reward;
      if (terminal != 2) {
        projector_->project(next_.v, &projection_);
        target += power(gamma_, tau) * representation_->value(projection_);
      }
      best = std::max(best, target);
    }
    if (best == -kInf) return 0;
    projector_->project(obs, &projection_);
    const double old = representation_->value(projection_);
    target_[0] = best;
    representation_->write(projection_, target_, 1.0);
    return std::fabs(best - old);
  }
};

GRL_REGISTER_TYPE(ViPredictor, "predictor/full/vi", "Deterministic model-based state-value function predictor");

}  // namespace
}  // namespace grl
