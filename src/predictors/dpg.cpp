// predictor/dpg: compatible off-policy deterministic actor-critic, COPDAC-Q (Silver, Lever, Heess,
// Degris, Wierstra & Riedmiller 2014, "Deterministic policy gradient algorithms", section 4.3).
// One projector phi(s) feeds three representations:
//   V(s)     critic_representation (state value, with critic_trace)
//   g(s)     advantage_representation, one output per action dimension: the local advantage
//            model A(s, a) = (a - mu(s))' g(s), i.e. g(s) estimates grad_a Q(s, a) at a = mu(s)
//   mu(s)    actor_representation, one output per action dimension
// Per transition (a = the executed action):
//   delta = r + gamma^tau V(s') - V(s) - (a - mu(s))' g(s)       (V(s') = 0 at an absorbing state;
//           the advantage of mu(s') at s' is 0 by construction)
//   mu(s) += beta_a g(s)            (theta += beta_a grad mu (grad mu' w))
//   g(s)  += alpha delta (a - mu(s)) (w += alpha delta phi(s, a), compatible features)
//   V(s)  += beta_v delta, with the trace (facts B.3)
// Representations normalise their updates per projection (facts B.2), so the rates are the
// fraction of the error corrected in one step.
#include "grl/predictors/predictor.h"
#include "grl/projectors/projector.h"
#include "td_common.h"

namespace grl {
namespace {

class DpgPredictor : public LoggedPredictor {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    LoggedPredictor::request(role, config);
    config->push_back(
        CRP::Double("alpha", "Advantage model learning rate", 0.01).range(0, 1).online());
    config->push_back(CRP::Double("beta_v", "Critic learning rate", 0.1).range(0, 1).online());
    config->push_back(CRP::Double("beta_a", "Actor learning rate", 0.01).range(0, 1).online());
    config->push_back(CRP::Double("gamma", "Discount rate", 0.97).range(0, 1));
    config->push_back(CRP::Double("lambda", "Trace decay rate", 0.65).range(0, 1));
    config->push_back(CRP::Obj("projector", "projector.state",
                               "Projects observations onto representation spaces"));
    config->push_back(CRP::Obj("critic_representation", "representation.value/state",
                               "State value function representation"));
    config->push_back(CRP::Obj("critic_trace", "trace", "Trace of critic projections").optional());
    config->push_back(
        CRP::Obj("advantage_representation", "representation",
                 "Local advantage model representation (one output per action dimension)"));
    config->push_back(CRP::Obj("actor_representation", "representation", "Action representation"));
  }

  void configure(Configuration& config) override {
    alpha_ = config.get<double>("alpha");
    beta_v_ = config.get<double>("beta_v");
    beta_a_ = config.get<double>("beta_a");
    gamma_ = config.get<double>("gamma");
    lambda_ = config.get<double>("lambda");
    projector_ = &config.require<Projector>("projector");
    critic_ = &config.require<Representation>("critic_representation");
    trace_ = config.object<Trace>("critic_trace");
    advantage_ = &config.require<Representation>("advantage_representation");
    actor_ = &config.require<Representation>("actor_representation");
    td::require_trace(trace_, lambda_, "critic_trace", path());
    if (advantage_->outputs() != actor_->outputs()) {
      throw ConfigError(
          "the advantage representation has " + std::to_string(advantage_->outputs()) +
              " outputs and the actor representation " + std::to_string(actor_->outputs()) +
              "; both need one per action dimension",
          path());
    }
    LoggedPredictor::configure(config);
  }

  void reconfigure(const Configuration& config) override {
    if (config.has("alpha")) alpha_ = config.get<double>("alpha");
    if (config.has("beta_v")) beta_v_ = config.get<double>("beta_v");
    if (config.has("beta_a")) beta_a_ = config.get<double>("beta_a");
    LoggedPredictor::reconfigure(config);
  }

  void update(const Transition& t) override { criticize(t); }

  double criticize(const Transition& t) override {
    log_transition(t);
    projector_->project(t.prev_obs, &p_);
    actor_->read(p_, &mu_);
    advantage_->read(p_, &g_);
    if (mu_.size() != t.prev_action.size()) {
      throw ConfigError("the actor representation has " + std::to_string(mu_.size()) +
                            " outputs but actions have " + std::to_string(t.prev_action.size()) +
                            " dimensions",
                        path());
    }
    explore_ = t.prev_action - mu_;
    double target = t.reward;
    if (!t.terminal) {
      projector_->project(t.obs, &next_);
      target += td::power(gamma_, t.tau) * critic_->value(next_);
    }
    const double delta = target - critic_->value(p_) - explore_.dot(g_);

    step_ = beta_a_ * g_;
    actor_->update(p_, step_);
    step_ = alpha_ * delta * explore_;
    advantage_->update(p_, step_);
    td::trace_step(*critic_, trace_, p_, beta_v_ * delta, td::power(gamma_ * lambda_, t.tau));
    return delta;
  }

  void finalize() override {
    if (trace_) trace_->clear();
  }

 private:
  double alpha_ = 0.01, beta_v_ = 0.1, beta_a_ = 0.01, gamma_ = 0.97, lambda_ = 0.65;
  Projector* projector_ = nullptr;
  Representation *critic_ = nullptr, *advantage_ = nullptr, *actor_ = nullptr;
  Trace* trace_ = nullptr;
  Vector mu_, g_, explore_, step_;
  Projection p_, next_;
};

GRL_REGISTER_TYPE(DpgPredictor, "predictor/dpg", "Deterministic policy gradient predictor");

}  // namespace
}  // namespace grl
