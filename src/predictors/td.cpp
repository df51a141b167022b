// predictor/td (algorithm facts B.3, B.4): TD(lambda) learning of a state-value function.
//
//   delta = r + gamma^tau V(s') - V(s)      (just r - V(s) at an absorbing state)
//   V(s) += alpha delta;  every trace entry e += alpha delta (gamma lambda)^tau weight(e);
//   then s joins the trace with decay (gamma lambda)^tau.
// As a critic it returns delta, computed before the update.
#include "grl/predictors/predictor.h"
#include "grl/projectors/projector.h"
#include "td_common.h"

namespace grl {
namespace {

class TdPredictor : public LoggedPredictor {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    LoggedPredictor::request(role, config);
    config->push_back(CRP::Double("alpha", "Learning rate", 0.2).range(0, 1).online());
    config->push_back(CRP::Double("gamma", "Discount rate", 0.97).range(0, 1));
    config->push_back(CRP::Double("lambda", "Trace decay rate", 0.65).range(0, 1));
    config->push_back(CRP::Obj("projector", "projector.observation",
                               "Projects observations onto representation space"));
    config->push_back(
        CRP::Obj("representation", "representation.value/state", "State value representation"));
    config->push_back(CRP::Obj("trace", "trace", "Trace of projections").optional());
  }

  void configure(Configuration& config) override {
    alpha_ = config.get<double>("alpha");
    gamma_ = config.get<double>("gamma");
    lambda_ = config.get<double>("lambda");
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

  void update(const Transition& t) override { criticize(t); }

  double criticize(const Transition& t) override {
    log_transition(t);
    projector_->project(t.prev_obs, &p_);
    double target = t.reward;
    if (!t.terminal) {
      projector_->project(t.obs, &next_);
      target += td::power(gamma_, t.tau) * representation_->value(next_);
    }
    return td::td_step(*representation_, trace_, p_, target, alpha_, td::power(gamma_ * lambda_, t.tau));
  }

  void finalize() override {
    if (trace_) trace_->clear();
  }

 private:
  double alpha_ = 0.2, gamma_ = 0.97, lambda_ = 0.65;
  Projector* projector_ = nullptr;
  Representation* representation_ = nullptr;
  Trace* trace_ = nullptr;
  Projection p_, next_;
};

GRL_REGISTER_TYPE(TdPredictor, "predictor/td", "TD value function predictor",
                  "predictor/critic/td");

}  // namespace
}  // namespace grl
