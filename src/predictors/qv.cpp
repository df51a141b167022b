// predictor/qv: QV(lambda) learning (Wiering 2005, "QV(lambda)-learning: a new on-policy
// reinforcement learning algorithm"). A state-value function V is learned by TD(lambda) and the
// action values Q bootstrap from V instead of from Q:
//
//   delta_V = r + gamma^tau V(s') - V(s);   V(s) += beta delta_V, with the trace (facts B.3)
//   delta_Q = r + gamma^tau V(s') - Q(s, a); Q(s, a) += alpha delta_Q  (one-step, no trace)
// Both targets use V(s') read before either update; at an absorbing state V(s') = 0. The trace
// holds V projections.
#include "grl/predictors/predictor.h"
#include "grl/projectors/projector.h"
#include "td_common.h"

namespace grl {
namespace {

class QvPredictor : public LoggedPredictor {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    LoggedPredictor::request(role, config);
    config->push_back(
        CRP::Double("alpha", "State-action value learning rate", 0.2).range(0, 1).online());
    config->push_back(CRP::Double("beta", "State value learning rate", 0.1).range(0, 1).online());
    config->push_back(CRP::Double("gamma", "Discount rate", 0.97).range(0, 1));
    config->push_back(CRP::Double("lambda", "Trace decay rate", 0.65).range(0, 1));
    config->push_back(CRP::Obj("q_projector", "projector.pair",
                               "Projects observation-action pairs onto representation space"));
    config->push_back(CRP::Obj("q_representation", "representation.value/action",
                               "State-action value representation (Q)"));
    config->push_back(CRP::Obj("v_projector", "projector.observation",
                               "Projects observations onto representation space"));
    config->push_back(CRP::Obj("v_representation", "representation.value/state",
                               "State value representation (V)"));
    config->push_back(CRP::Obj("trace", "trace", "Trace of projections").optional());
  }

  void configure(Configuration& config) override {
    alpha_ = config.get<double>("alpha");
    beta_ = config.get<double>("beta");
    gamma_ = config.get<double>("gamma");
    lambda_ = config.get<double>("lambda");
    q_projector_ = &config.require<Projector>("q_projector");
    q_representation_ = &config.require<Representation>("q_representation");
    v_projector_ = &config.require<Projector>("v_projector");
    v_representation_ = &config.require<Representation>("v_representation");
    trace_ = config.object<Trace>("trace");
    td::require_trace(trace_, lambda_, "trace", path());
    LoggedPredictor::configure(config);
  }

  void reconfigure(const Configuration& config) override {
    if (config.has("alpha")) alpha_ = config.get<double>("alpha");
    if (config.has("beta")) beta_ = config.get<double>("beta");
    LoggedPredictor::reconfigure(config);
  }

  void update(const Transition& t) override {
    log_transition(t);
    v_projector_->project(t.prev_obs, &vp_);
    concatenate(t.prev_obs, t.prev_action, &in_);
    q_projector_->project(in_, &qp_);
    double target = t.reward;
    if (!t.terminal) {
      v_projector_->project(t.obs, &vnext_);
      target += td::power(gamma_, t.tau) * v_representation_->value(vnext_);
    }
    const double delta_v = target - v_representation_->value(vp_);
    const double delta_q = target - q_representation_->value(qp_);
    td::trace_step(*v_representation_, trace_, vp_, beta_ * delta_v,
                   td::power(gamma_ * lambda_, t.tau));
    q_representation_->update(qp_, alpha_ * delta_q);
  }

  void finalize() override {
    if (trace_) trace_->clear();
  }

 private:
  double alpha_ = 0.2, beta_ = 0.1, gamma_ = 0.97, lambda_ = 0.65;
  Projector *q_projector_ = nullptr, *v_projector_ = nullptr;
  Representation *q_representation_ = nullptr, *v_representation_ = nullptr;
  Trace* trace_ = nullptr;
  Vector in_;
  Projection vp_, vnext_, qp_;
};

GRL_REGISTER_TYPE(QvPredictor, "predictor/qv", "QV on-policy value function predictor",
                  "predictor/critic/qv");

}  // namespace
}  // namespace grl
