// predictor/ggq: Greedy-GQ (Maei, Szepesvari, Bhatnagar & Sutton 2010, "Toward off-policy
// learning control with function approximation"), a gradient-TD control method. The
// representation has two outputs at every (s, a): output 0 is the action value Q = theta'phi,
// output 1 the secondary weights' estimate w'phi of the expected TD error.
//
//   delta  = r + gamma^tau sum_b pi(b|s') Q(s', b) - Q(s, a)     (r - Q(s, a) at an absorbing
//   state) theta += alpha [delta phi(s,a) - gamma^tau (w'phi(s,a)) sum_b pi(b|s') phi(s', b)] w +=
//   alpha eta [delta - w'phi(s,a)] phi(s,a)
// with pi the target policy's distribution (greedy: uniform over the maxima). Updates go through
// the representation, which normalises them per projection (facts B.2) like every other
// predictor, so alpha is the fraction of the TD error corrected in one step.
#include "grl/policies/policy.h"
#include "grl/predictors/predictor.h"
#include "grl/projectors/projector.h"
#include "td_common.h"

namespace grl {
namespace {

class GgqPredictor : public LoggedPredictor {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    LoggedPredictor::request(role, config);
    config->push_back(CRP::Double("alpha", "Learning rate", 0.2).range(0, 1).online());
    config->push_back(
        CRP::Double("eta", "Relative secondary learning rate (actual is alpha*eta)", 0.1)
            .min(0)
            .online());
    config->push_back(CRP::Double("gamma", "Discount rate", 0.97).range(0, 1));
    config->push_back(CRP::Obj("projector", "projector.pair",
                               "Projects observation-action pairs onto representation space"));
    config->push_back(
        CRP::Obj("representation", "representation.value/action", "(Q, w) representation"));
    config->push_back(CRP::Obj("policy", "mapping/policy/value", "Greedy target policy"));
  }

  void configure(Configuration& config) override {
    alpha_ = config.get<double>("alpha");
    eta_ = config.get<double>("eta");
    gamma_ = config.get<double>("gamma");
    projector_ = &config.require<Projector>("projector");
    representation_ = &config.require<Representation>("representation");
    policy_ = &config.require<ValuePolicy>("policy");
    if (representation_->outputs() < 2) {
      throw ConfigError(
          "the representation has " + std::to_string(representation_->outputs()) +
              " output; Greedy-GQ needs 2 (Q and the secondary weights w): set outputs: 2",
          path());
    }
    check_rate();
    LoggedPredictor::configure(config);
  }

  void reconfigure(const Configuration& config) override {
    if (config.has("alpha")) alpha_ = config.get<double>("alpha");
    if (config.has("eta")) eta_ = config.get<double>("eta");
    if (config.has("alpha") || config.has("eta")) check_rate();
    LoggedPredictor::reconfigure(config);
  }

  void update(const Transition& t) override {
    log_transition(t);
    concatenate(t.prev_obs, t.prev_action, &in_);
    projector_->project(in_, &p_);
    representation_->read(p_, &out_);
    const double q = out_[0], w = out_[1];
    double target = t.reward;
    size_t n = 0;
    const double discount = td::power(gamma_, t.tau);
    if (!t.terminal) {
      next_.v = t.obs;
      policy_->distribution(next_, &distribution_);
      const std::vector<Vector>& actions = policy_->actions(next_);
      n = actions.size();
      projector_->project(t.obs, actions, &variants_);
      double expected = 0;
      for (size_t k = 0; k < n; ++k) {
        const double pk = distribution_[static_cast<Eigen::Index>(k)];
        if (pk != 0) expected += pk * representation_->value(variants_[k]);
      }
      target += discount * expected;
    }
    const double delta = target - q;
    step_.resize(out_.size());
    step_.setZero();
    step_[0] = alpha_ * delta;
    step_[1] = alpha_ * eta_ * (delta - w);
    representation_->update(p_, step_);
    for (size_t k = 0; k < n; ++k) {
      const double pk = distribution_[static_cast<Eigen::Index>(k)];
      if (pk != 0) representation_->update(variants_[k], -alpha_ * discount * w * pk);
    }
  }

 private:
  void check_rate() const {
    if (alpha_ * eta_ > 1) {
      throw ConfigError("alpha*eta is " + std::to_string(alpha_ * eta_) +
                            "; the secondary learning rate must not exceed 1",
                        path());
    }
  }

  double alpha_ = 0.2, eta_ = 0.1, gamma_ = 0.97;
  Projector* projector_ = nullptr;
  Representation* representation_ = nullptr;
  ValuePolicy* policy_ = nullptr;
  Vector in_, out_, step_, distribution_;
  Observation next_;
  Projection p_;
  std::vector<Projection> variants_;
};

GRL_REGISTER_TYPE(GgqPredictor, "predictor/ggq", "Greedy-GQ off-policy value function predictor",
                  "predictor/critic/ggq");

}  // namespace
}  // namespace grl
