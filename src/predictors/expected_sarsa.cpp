// predictor/expected_sarsa (algorithm facts B.3, B.4): like SARSA, but the target averages the
// next state's action values over the target policy instead of using the sampled next action.
//
//   delta = r + gamma^tau sum_a pi(a|s') Q(s', a) - Q(s, a)      (r - Q(s, a) at an absorbing
//   state)
// with pi the distribution of the policy's sampler (epsilon-greedy: eps/|A| + (1-eps)/#maxima on
// the maxima). Traces as in SARSA.
#include "grl/policies/policy.h"
#include "grl/predictors/predictor.h"
#include "grl/projectors/projector.h"
#include "td_common.h"

namespace grl {
namespace {

class ExpectedSarsaPredictor : public LoggedPredictor {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    LoggedPredictor::request(role, config);
    config->push_back(CRP::Double("alpha", "Learning rate", 0.2).range(0, 1).online());
    config->push_back(CRP::Double("gamma", "Discount rate", 0.97).range(0, 1));
    config->push_back(CRP::Double("lambda", "Trace decay rate", 0.65).range(0, 1));
    config->push_back(CRP::Obj("projector", "projector.pair",
                               "Projects observation-action pairs onto representation space"));
    config->push_back(
        CRP::Obj("representation", "representation.value/action", "Q-value representation"));
    config->push_back(CRP::Obj("policy", "mapping/policy/value", "Value based target policy"));
    config->push_back(CRP::Obj("trace", "trace", "Trace of projections").optional());
  }

  void configure(Configuration& config) override {
    alpha_ = config.get<double>("alpha");
    gamma_ = config.get<double>("gamma");
    lambda_ = config.get<double>("lambda");
    projector_ = &config.require<Projector>("projector");
    representation_ = &config.require<Representation>("representation");
    policy_ = &config.require<ValuePolicy>("policy");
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
    double target = t.reward;
    if (!t.terminal) {
      next_.v = t.obs;
      policy_->values(next_, &values_);
      policy_->distribution(next_, &distribution_);
      target += td::power(gamma_, t.tau) * values_.dot(distribution_);
    }
    td::td_step(*representation_, trace_, p_, target, alpha_, td::power(gamma_ * lambda_, t.tau));
  }

  void finalize() override {
    if (trace_) trace_->clear();
  }

 private:
  double alpha_ = 0.2, gamma_ = 0.97, lambda_ = 0.65;
  Projector* projector_ = nullptr;
  Representation* representation_ = nullptr;
  ValuePolicy* policy_ = nullptr;
  Trace* trace_ = nullptr;
  Vector in_, values_, distribution_;
  Observation next_;
  Projection p_;
};

GRL_REGISTER_TYPE(ExpectedSarsaPredictor, "predictor/expected_sarsa",
                  "Expected SARSA low-variance on-policy value function predictor",
                  "predictor/critic/expected_sarsa");

}  // namespace
}  // namespace grl
