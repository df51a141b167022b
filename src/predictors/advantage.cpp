// predictor/advantage: advantage learning (Baird 1995, "Residual algorithms: reinforcement
// learning with function approximation"; Harmon & Baird 1996). The representation holds
// advantages A(s, a); V(s) = max_b A(s, b) over the discretized actions. With kappa the
// advantage scaling factor (Baird's k dt):
//
//   target = V(s) + (r + gamma^tau V(s') - V(s)) / kappa      (V(s') = 0 at an absorbing state)
//   delta  = target - A(s, a);  A(s, a) += alpha delta; traces as in SARSA (facts B.3; like naive
//   Q(lambda) the trace is not cut after exploratory actions).
// kappa = 1 is Q-learning; a smaller kappa widens the gap between the best and the other actions,
// which keeps the greedy action well defined when time steps are short.
#include "grl/discretizers/discretizer.h"
#include "grl/predictors/predictor.h"
#include "grl/projectors/projector.h"
#include "td_common.h"

namespace grl {
namespace {

class AdvantagePredictor : public LoggedPredictor {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    LoggedPredictor::request(role, config);
    config->push_back(CRP::Double("alpha", "Learning rate", 0.2).range(0, 1).online());
    config->push_back(CRP::Double("gamma", "Discount rate", 0.97).range(0, 1));
    config->push_back(CRP::Double("lambda", "Trace decay rate", 0.65).range(0, 1));
    config->push_back(CRP::Double("kappa", "Advantage scaling factor", 1.0).range(0.001, 1));
    config->push_back(CRP::Obj("discretizer", "discretizer.action", "Action discretizer"));
    config->push_back(CRP::Obj("projector", "projector.pair",
                               "Projects observation-action pairs onto representation space"));
    config->push_back(
        CRP::Obj("representation", "representation.value/action", "A-value representation"));
    config->push_back(CRP::Obj("trace", "trace", "Trace of projections").optional());
  }

  void configure(Configuration& config) override {
    alpha_ = config.get<double>("alpha");
    gamma_ = config.get<double>("gamma");
    lambda_ = config.get<double>("lambda");
    kappa_ = config.get<double>("kappa");
    discretizer_ = &config.require<Discretizer>("discretizer");
    projector_ = &config.require<Projector>("projector");
    representation_ = &config.require<Representation>("representation");
    trace_ = config.object<Trace>("trace");
    td::require_trace(trace_, lambda_, "trace", path());
    LoggedPredictor::configure(config);
  }

  void reconfigure(const Configuration& config) override {
    if (config.has("alpha")) alpha_ = config.get<double>("alpha");
    LoggedPredictor::reconfigure(config);
  }

  void update(const Transition& t) override {
    log_transition(t);
    concatenate(t.prev_obs, t.prev_action, &in_);
    projector_->project(in_, &p_);
    const double v = max_value(t.prev_obs);
    double backup = t.reward;
    if (!t.terminal) backup += td::power(gamma_, t.tau) * max_value(t.obs);
    const double target = v + (backup - v) / kappa_;
    td::td_step(*representation_, trace_, p_, target, alpha_, td::power(gamma_ * lambda_, t.tau));
  }

  void finalize() override {
    if (trace_) trace_->clear();
  }

 private:
  double max_value(const Vector& obs) {
    const std::vector<Vector>& actions = discretizer_->options(obs);
    projector_->project(obs, actions, &variants_);
    double best = -kInf;
    for (size_t k = 0; k < actions.size(); ++k)
      best = std::max(best, representation_->value(variants_[k]));
    return best;
  }

  double alpha_ = 0.2, gamma_ = 0.97, lambda_ = 0.65, kappa_ = 1;
  Discretizer* discretizer_ = nullptr;
  Projector* projector_ = nullptr;
  Representation* representation_ = nullptr;
  Trace* trace_ = nullptr;
  Vector in_;
  Projection p_;
  std::vector<Projection> variants_;
};

GRL_REGISTER_TYPE(AdvantagePredictor, "predictor/advantage",
                  "Advantage learning off-policy value function predictor",
                  "predictor/critic/advantage");

}  // namespace
}  // namespace grl
