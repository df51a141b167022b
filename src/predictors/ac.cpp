// Actor-critic predictors (algorithm facts B.5): a critic learns values by TD(lambda) and judges
// every transition; an actor moves towards executed actions that turned out well.
//
//   predictor/ac/action       V critic; continuous actor u(s) (policy mapping/policy/action)
//   predictor/ac/probability  V critic; action preferences p(s, a)
//   (mapping/policy/action_probability) predictor/ac/q            Q critic (SARSA, optionally
//   advantage-scaled); continuous actor predictor/ac/qv           V critic plus advantages A(s, a)
//   = Q - V; continuous actor
//
// Continuous actors (update_method):
//   proportional: du = critique (a - u)          cacla: du = a - u, only when critique > 0
// du is clipped per dimension to +-step_limit (if given) and the actor output at s moves by
// beta du (beta_a for ac/qv); with an actor trace the older entries move by beta du
// (gamma lambda)^tau weight(e), as for the critics (facts B.3).
//
// The reference does not pass the episode boundary on to the critic, so its critic trace leaks
// from one episode into the next; here finalize() (called at every episode start) clears the
// critic trace as well as the actor trace.
#include "grl/discretizers/discretizer.h"
#include "grl/policies/policy.h"
#include "grl/predictors/predictor.h"
#include "grl/projectors/projector.h"
#include "td_common.h"

namespace grl {
namespace {

// The continuous actor shared by ac/action, ac/q and ac/qv.
class ContinuousActor {
 public:
  static void request(ConfigurationRequest* config) {
    config->push_back(CRP::Str("update_method", "Actor update method", "proportional")
                          .options({"proportional", "cacla"}));
    config->push_back(CRP::Vec("step_limit", "Actor exploration step limit", Vector()));
    config->push_back(CRP::Obj("actor_projector", "projector.observation",
                               "Projects observations onto actor representation space"));
    config->push_back(
        CRP::Obj("actor_representation", "representation.action", "Action representation"));
    config->push_back(CRP::Obj("actor_trace", "trace", "Trace of actor projections").optional());
  }

  void configure(Configuration& config, const std::string& path) {
    cacla_ = config.get<std::string>("update_method") == "cacla";
    step_limit_ = config.get<Vector>("step_limit");
    if ((step_limit_.array() < 0).any())
      throw ConfigError("'step_limit' must not be negative", path);
    projector_ = &config.require<Projector>("actor_projector");
    representation_ = &config.require<Representation>("actor_representation");
    trace_ = config.object<Trace>("actor_trace");
    path_ = path;
  }

  // The actor's action at `obs` (valid until the next call).
  const Vector& output(const Vector& obs) {
    projector_->project(obs, &p_);
    representation_->read(p_, &u_);
    return u_;
  }

  // Moves the actor at `obs` according to the critique of executing `action` there.
  void update(const Vector& obs, const Vector& action, double critique, double beta, double decay) {
    output(obs);
    if (u_.size() != action.size()) {
      throw ConfigError("the actor representation has " + std::to_string(u_.size()) +
                            " outputs but actions have " + std::to_string(action.size()) +
                            " dimensions; set its 'outputs'",
                        path_);
    }
    if (cacla_ && !(critique > 0)) {
      if (trace_) trace_->add(p_, decay);
      return;
    }
    du_ = action - u_;
    if (!cacla_) du_ *= critique;
    td::clip_step(step_limit_, &du_);
    du_ *= beta;
    td::trace_step(*representation_, trace_, p_, du_, decay, &scratch_);
  }

  void clear() {
    if (trace_) trace_->clear();
  }

 private:
  bool cacla_ = false;
  Vector step_limit_, u_, du_, scratch_;
  Projector* projector_ = nullptr;
  Representation* representation_ = nullptr;
  Trace* trace_ = nullptr;
  Projection p_;
  std::string path_;
};

// The V critic shared by ac/action and ac/probability: TD(lambda) with alpha, returning delta
// computed before its update (facts B.4).
class StateCritic {
 public:
  static void request(ConfigurationRequest* config) {
    config->push_back(CRP::Obj("critic_projector", "projector.observation",
                               "Projects observations onto critic representation space"));
    config->push_back(CRP::Obj("critic_representation", "representation.value/state",
                               "Value function representation"));
    config->push_back(CRP::Obj("critic_trace", "trace", "Trace of critic projections").optional());
  }

  void configure(Configuration& config, double lambda, const std::string& path) {
    projector_ = &config.require<Projector>("critic_projector");
    representation_ = &config.require<Representation>("critic_representation");
    trace_ = config.object<Trace>("critic_trace");
    td::require_trace(trace_, lambda, "critic_trace", path);
  }

  double criticize(const Transition& t, double alpha, double gamma, double lambda) {
    projector_->project(t.prev_obs, &p_);
    double target = t.reward;
    if (!t.terminal) {
      projector_->project(t.obs, &next_);
      target += td::power(gamma, t.tau) * representation_->value(next_);
    }
    return td::td_step(*representation_, trace_, p_, target, alpha, td::power(gamma * lambda, t.tau));
  }

  void clear() {
    if (trace_) trace_->clear();
  }

 private:
  Projector* projector_ = nullptr;
  Representation* representation_ = nullptr;
  Trace* trace_ = nullptr;
  Projection p_, next_;
};

void request_rates(ConfigurationRequest* config) {
  config->push_back(CRP::Double("gamma", "Discount rate", 0.97).range(0, 1));
  config->push_back(CRP::Double("lambda", "Trace decay rate", 0.65).range(0, 1));
}

class ActionAcPredictor : public LoggedPredictor {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    LoggedPredictor::request(role, config);
    config->push_back(CRP::Double("alpha", "Critic learning rate", 0.2).range(0, 1).online());
    config->push_back(CRP::Double("beta", "Actor learning rate", 0.01).range(0, 1).online());
    request_rates(config);
    ContinuousActor::request(config);
    StateCritic::request(config);
  }

  void configure(Configuration& config) override {
    alpha_ = config.get<double>("alpha");
    beta_ = config.get<double>("beta");
    gamma_ = config.get<double>("gamma");
    lambda_ = config.get<double>("lambda");
    critic_.configure(config, lambda_, path());
    actor_.configure(config, path());
    LoggedPredictor::configure(config);
  }

  void reconfigure(const Configuration& config) override {
    if (config.has("alpha")) alpha_ = config.get<double>("alpha");
    if (config.has("beta")) beta_ = config.get<double>("beta");
    LoggedPredictor::reconfigure(config);
  }

  void update(const Transition& t) override { criticize(t); }

  double criticize(const Transition& t) override {
    log_transition(t);
    const double delta = critic_.criticize(t, alpha_, gamma_, lambda_);
    actor_.update(t.prev_obs, t.prev_action, delta, beta_, td::power(gamma_ * lambda_, t.tau));
    return delta;
  }

  void finalize() override {
    critic_.clear();
    actor_.clear();
  }

 private:
  double alpha_ = 0.2, beta_ = 0.01, gamma_ = 0.97, lambda_ = 0.65;
  StateCritic critic_;
  ContinuousActor actor_;
};

GRL_REGISTER_TYPE(ActionAcPredictor, "predictor/ac/action",
                  "Actor-critic predictor for direct action policies",
                  "predictor/ac/deterministic");

// Preferences p(s, a) over discrete actions; the executed action is first mapped to the nearest
// discrete action, so the preference that changes is the one the policy reads.
class ProbabilityAcPredictor : public LoggedPredictor {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    LoggedPredictor::request(role, config);
    config->push_back(CRP::Double("alpha", "Critic learning rate", 0.2).range(0, 1).online());
    config->push_back(CRP::Double("beta", "Actor learning rate", 0.1).min(0).online());
    request_rates(config);
    StateCritic::request(config);
    config->push_back(
        CRP::Obj("actor_projector", "projector.pair",
                 "Projects observation-action pairs onto actor representation space"));
    config->push_back(CRP::Obj("actor_representation", "representation.value/action",
                               "Action-probability representation"));
    config->push_back(CRP::Obj("actor_trace", "trace", "Trace of actor projections").optional());
    config->push_back(CRP::Obj("discretizer", "discretizer.action", "Action discretizer"));
  }

  void configure(Configuration& config) override {
    alpha_ = config.get<double>("alpha");
    beta_ = config.get<double>("beta");
    gamma_ = config.get<double>("gamma");
    lambda_ = config.get<double>("lambda");
    critic_.configure(config, lambda_, path());
    actor_projector_ = &config.require<Projector>("actor_projector");
    actor_representation_ = &config.require<Representation>("actor_representation");
    actor_trace_ = config.object<Trace>("actor_trace");
    discretizer_ = &config.require<Discretizer>("discretizer");
    LoggedPredictor::configure(config);
  }

  void reconfigure(const Configuration& config) override {
    if (config.has("alpha")) alpha_ = config.get<double>("alpha");
    if (config.has("beta")) beta_ = config.get<double>("beta");
    LoggedPredictor::reconfigure(config);
  }

  void update(const Transition& t) override { criticize(t); }

  double criticize(const Transition& t) override {
    log_transition(t);
    const double delta = critic_.criticize(t, alpha_, gamma_, lambda_);
    const std::vector<Vector>& actions = discretizer_->options(t.prev_obs);
    const Vector& a = actions[discretizer_->discretize(t.prev_action)];
    concatenate(t.prev_obs, a, &in_);
    actor_projector_->project(in_, &p_);
    td::trace_step(*actor_representation_, actor_trace_, p_, beta_ * delta,
                   td::power(gamma_ * lambda_, t.tau));
    return delta;
  }

  void finalize() override {
    critic_.clear();
    if (actor_trace_) actor_trace_->clear();
  }

 private:
  double alpha_ = 0.2, beta_ = 0.1, gamma_ = 0.97, lambda_ = 0.65;
  StateCritic critic_;
  Projector* actor_projector_ = nullptr;
  Representation* actor_representation_ = nullptr;
  Trace* actor_trace_ = nullptr;
  Discretizer* discretizer_ = nullptr;
  Vector in_;
  Projection p_;
};

GRL_REGISTER_TYPE(ProbabilityAcPredictor, "predictor/ac/probability",
                  "Actor-critic predictor for action-probability policies",
                  "predictor/ac/stochastic");

// Q critic. With u = u(s) the actor's action and V(s') the value of the next state (the `target`
// mapping if given, else Q(s', a') as in SARSA; 0 at an absorbing state):
//   y = Q(s, u) + (r + gamma^tau V(s') - Q(s, u)) / kappa        (kappa = 1: the SARSA target)
//   Q(s, a) += alpha (y - Q(s, a)) with the critic trace
//   critique = y - Q(s, u), with Q(s, u) read after the critic update (facts B.4).
class QAcPredictor : public LoggedPredictor {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    LoggedPredictor::request(role, config);
    config->push_back(CRP::Double("alpha", "Critic learning rate", 0.2).range(0, 1).online());
    config->push_back(CRP::Double("beta", "Actor learning rate", 0.01).range(0, 1).online());
    request_rates(config);
    config->push_back(CRP::Double("kappa", "Advantage scaling factor", 1.0).range(0.001, 1));
    ContinuousActor::request(config);
    config->push_back(CRP::Obj("target", "mapping", "Target value at next state").optional());
    config->push_back(
        CRP::Obj("critic_projector", "projector.pair",
                 "Projects observation-action pairs onto critic representation space"));
    config->push_back(CRP::Obj("critic_representation", "representation.value/action",
                               "Value function representation"));
    config->push_back(CRP::Obj("critic_trace", "trace", "Trace of critic projections").optional());
  }

  void configure(Configuration& config) override {
    alpha_ = config.get<double>("alpha");
    beta_ = config.get<double>("beta");
    gamma_ = config.get<double>("gamma");
    lambda_ = config.get<double>("lambda");
    kappa_ = config.get<double>("kappa");
    actor_.configure(config, path());
    target_ = config.object<Mapping>("target");
    critic_projector_ = &config.require<Projector>("critic_projector");
    critic_representation_ = &config.require<Representation>("critic_representation");
    critic_trace_ = config.object<Trace>("critic_trace");
    td::require_trace(critic_trace_, lambda_, "critic_trace", path());
    LoggedPredictor::configure(config);
  }

  void reconfigure(const Configuration& config) override {
    if (config.has("alpha")) alpha_ = config.get<double>("alpha");
    if (config.has("beta")) beta_ = config.get<double>("beta");
    LoggedPredictor::reconfigure(config);
  }

  void update(const Transition& t) override { criticize(t); }

  double criticize(const Transition& t) override {
    log_transition(t);
    concatenate(t.prev_obs, t.prev_action, &in_);
    critic_projector_->project(in_, &pa_);
    concatenate(t.prev_obs, actor_.output(t.prev_obs), &in_);
    critic_projector_->project(in_, &pu_);
    double backup = t.reward;
    if (!t.terminal) {
      double next;
      if (target_ != nullptr) {
        next = target_->read(t.obs, &target_out_);
      } else {
        concatenate(t.obs, t.action, &in_);
        critic_projector_->project(in_, &next_);
        next = critic_representation_->value(next_);
      }
      backup += td::power(gamma_, t.tau) * next;
    }
    const double qu = critic_representation_->value(pu_);
    const double y = qu + (backup - qu) / kappa_;
    const double decay = td::power(gamma_ * lambda_, t.tau);
    td::trace_step(*critic_representation_, critic_trace_, pa_,
                   alpha_ * (y - critic_representation_->value(pa_)), decay);
    const double critique = y - critic_representation_->value(pu_);
    actor_.update(t.prev_obs, t.prev_action, critique, beta_, decay);
    return critique;
  }

  void finalize() override {
    if (critic_trace_) critic_trace_->clear();
    actor_.clear();
  }

 private:
  double alpha_ = 0.2, beta_ = 0.01, gamma_ = 0.97, lambda_ = 0.65, kappa_ = 1;
  ContinuousActor actor_;
  Mapping* target_ = nullptr;
  Projector* critic_projector_ = nullptr;
  Representation* critic_representation_ = nullptr;
  Trace* critic_trace_ = nullptr;
  Vector in_, target_out_;
  Projection pa_, pu_, next_;
};

GRL_REGISTER_TYPE(QAcPredictor, "predictor/ac/q",
                  "Actor-critic predictor for direct action policies with a Q-value based critic");

// V critic by TD(lambda) with beta_v; the Q critic stores advantages, learned one-step towards
// the TD error (an unbiased sample of Q(s, a) - V(s)):
//   delta = r + gamma^tau V(s') - V(s);   A(s, a) += alpha (delta - A(s, a))
//   critique = A(s, a) - A(s, u), after the update.
class QvAcPredictor : public LoggedPredictor {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    LoggedPredictor::request(role, config);
    config->push_back(CRP::Double("alpha", "Critic Q learning rate", 0.2).range(0, 1).online());
    config->push_back(CRP::Double("beta_v", "Critic V learning rate", 0.1).range(0, 1).online());
    config->push_back(CRP::Double("beta_a", "Actor learning rate", 0.01).range(0, 1).online());
    request_rates(config);
    ContinuousActor::request(config);
    config->push_back(
        CRP::Obj("critic_q_projector", "projector.pair",
                 "Projects observation-action pairs onto critic Q representation space"));
    config->push_back(CRP::Obj("critic_q_representation", "representation.value/action",
                               "Q Value function representation"));
    config->push_back(CRP::Obj("critic_v_projector", "projector.observation",
                               "Projects observations onto critic V representation space"));
    config->push_back(CRP::Obj("critic_v_representation", "representation.value/state",
                               "V Value function representation"));
    config->push_back(
        CRP::Obj("critic_v_trace", "trace", "Trace of critic V projections").optional());
  }

  void configure(Configuration& config) override {
    alpha_ = config.get<double>("alpha");
    beta_v_ = config.get<double>("beta_v");
    beta_a_ = config.get<double>("beta_a");
    gamma_ = config.get<double>("gamma");
    lambda_ = config.get<double>("lambda");
    actor_.configure(config, path());
    q_projector_ = &config.require<Projector>("critic_q_projector");
    q_representation_ = &config.require<Representation>("critic_q_representation");
    v_projector_ = &config.require<Projector>("critic_v_projector");
    v_representation_ = &config.require<Representation>("critic_v_representation");
    v_trace_ = config.object<Trace>("critic_v_trace");
    td::require_trace(v_trace_, lambda_, "critic_v_trace", path());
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
    v_projector_->project(t.prev_obs, &vp_);
    double target = t.reward;
    if (!t.terminal) {
      v_projector_->project(t.obs, &vnext_);
      target += td::power(gamma_, t.tau) * v_representation_->value(vnext_);
    }
    const double decay = td::power(gamma_ * lambda_, t.tau);
    const double delta = td::td_step(*v_representation_, v_trace_, vp_, target, beta_v_, decay);

    concatenate(t.prev_obs, t.prev_action, &in_);
    q_projector_->project(in_, &pa_);
    concatenate(t.prev_obs, actor_.output(t.prev_obs), &in_);
    q_projector_->project(in_, &pu_);
    q_representation_->update(pa_, alpha_ * (delta - q_representation_->value(pa_)));
    const double critique = q_representation_->value(pa_) - q_representation_->value(pu_);
    actor_.update(t.prev_obs, t.prev_action, critique, beta_a_, decay);
    return critique;
  }

  void finalize() override {
    if (v_trace_) v_trace_->clear();
    actor_.clear();
  }

 private:
  double alpha_ = 0.2, beta_v_ = 0.1, beta_a_ = 0.01, gamma_ = 0.97, lambda_ = 0.65;
  ContinuousActor actor_;
  Projector *q_projector_ = nullptr, *v_projector_ = nullptr;
  Representation *q_representation_ = nullptr, *v_representation_ = nullptr;
  Trace* v_trace_ = nullptr;
  Vector in_;
  Projection vp_, vnext_, pa_, pu_;
};

GRL_REGISTER_TYPE(QvAcPredictor, "predictor/ac/qv",
                  "Actor-critic predictor for direct action policies with a Q critic storing "
                  "advantages over a V critic");

}  // namespace
}  // namespace grl
