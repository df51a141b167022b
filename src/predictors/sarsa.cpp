// predictor/sarsa (algorithm facts B.3, B.4): on-policy TD control with eligibility traces.
//
//   delta = r + gamma^tau Q(s', a') - Q(s, a)      (just r - Q(s, a) at an absorbing state)
//   Q(s, a) += alpha delta;  every trace entry e += alpha delta (gamma lambda)^tau weight(e);
//   then (s, a) joins the trace with decay (gamma lambda)^tau.

#include "grl/predictors/predictor.h"
#include "grl/projectors/projector.h"
#include "grl/representations/representation.h"
#include "grl/traces/trace.h"
#include "td_common.h"

namespace grl {
namespace {

class SarsaPredictor : public LoggedPredictor {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    LoggedPredictor::request(role, config);
    config->push_back(CRP::Double("alpha", "Learning rate", 0.2).range(0, 1).online());
    config->push_back(CRP::Double("gamma", "Discount rate", 0.97).range(0, 1));
    config->push_back(CRP::Double("lambda", "Trace decay rate", 0.65).range(0, 1));
    config->push_back(CRP::Obj("projector", "projector.pair", "Projects observation-action pairs onto representation space"));
    config->push_back(CRP::Obj("representation", "representation.value/action", "Q-value representation"));
    config->push_back(CRP::Obj("trace", "trace", "Trace of projections").optional());
  }

  void configure(Configuration& config) override {
    alpha_ = config.get<double>("alpha");
    gamma_ = config.get<double>("gamma");
    lambda_ = config.get<double>("lambda");
    projector_ = &config.require<Projector>("projector");
    representation_ = &config.require<Representation>("representation");
    trace_ = config.object<Trace>("trace");
    if (trace_ == nullptr && lambda_ > 0)
      throw ConfigError("lambda is " + std::to_string(lambda_) + " but no trace is given; add a trace or set lambda to 0", path());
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
    if (!t.terminal) target += td::power(gamma_, t.tau) * next_value(t);
    td::td_step(*representation_, trace_, p_, target, alpha_, td::power(gamma_ * lambda_, t.tau));
  }

  void finalize() override {
    if (trace_) trace_->clear();
  }

 private:
  // Q(s', a'): the policy's read of it when that holds (Transition::ValueRead), read anew
  // otherwise.
  double next_value(const Transition& t) {
    const Transition::ValueRead& r = t.next_read;
    if (r.version != 0 && r.projector == projector_ && r.representation == representation_ &&
        r.version == representation_->version())
      return r.value;
    concatenate(t.obs, t.action, &in_);
    projector_->project(in_, &next_);
    return representation_->value(next_);
  }

  double alpha_ = 0.2, gamma_ = 0.97, lambda_ = 0.65;
  Projector* projector_ = nullptr;
  Representation* representation_ = nullptr;
  Trace* trace_ = nullptr;
  Vector in_;
  Projection p_, next_;
};

GRL_REGISTER_TYPE(SarsaPredictor, "predictor/sarsa", "SARSA on-policy value function predictor",
                  "predictor/critic/sarsa");

}  // namespace
}  // namespace grl
