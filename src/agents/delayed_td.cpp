// agent/delayed_td: TD learning when the action takes effect with a delay of a fraction
// `control_delay` of the control step. During each step the previous action is still applied
// for part of the step, so the observation alone is not a Markov state; (observation, previous
// action) is. With control_delay > 0 the agent therefore gives its policy and predictor the
// observation extended with the previous action, [obs, a_prev] (a_prev = obs.u or zeros at an
// episode start, of size action_dims); their projectors must take observation_dims + action_dims inputs. With
// control_delay = 0 it is exactly agent/td. Delays of a whole step or more would need more past
// actions and are not supported (control_delay is limited to [0, 1]).
#include "grl/agents/agent.h"
#include "grl/policies/policy.h"
#include "grl/predictors/predictor.h"

namespace grl {
namespace {

class DelayedTdAgent : public Agent {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Obj("policy", "mapping/policy", "Control policy"));
    config->push_back(CRP::Obj("predictor", "predictor", "Value function predictor"));
    config->push_back(CRP::Double("control_delay", "Relative control delay: 0 (no delay) - 1 (one timestep delay)", 0)
                          .range(0, 1));
    config->push_back(CRP::Int("action_dims", "int.action_dims", "Number of action dimensions (size of the previous action)", 1)
                          .min(1)
                          .system());
  }

  void configure(Configuration& config) override {
    policy_ = &config.require<Policy>("policy");
    predictor_ = &config.require<Predictor>("predictor");
    delay_ = config.get<double>("control_delay");
    zeros_.setZero(config.get<int64_t>("action_dims"));
  }

  void start(const Observation& obs, Action* action) override {
    predictor_->finalize();
    time_ = 0;
    extend(obs, obs.u.size() == zeros_.size() ? obs.u : zeros_, &ext_);
    policy_->act(time_, ext_, action);
    transition_.prev_obs = ext_.v;
    transition_.prev_action = action->v;
  }

  void step(double tau, const Observation& obs, double reward, Action* action) override {
    time_ += tau;
    extend(obs, transition_.prev_action, &ext_);
    policy_->act(time_, ext_, action);
    transition_.tau = tau;
    transition_.reward = reward;
    transition_.obs = ext_.v;
    transition_.action = action->v;
    transition_.terminal = false;
    predictor_->update(transition_);
    transition_.prev_obs.swap(transition_.obs);
    transition_.prev_action = action->v;
  }

  void end(double tau, const Observation& obs, double reward) override {
    extend(obs, transition_.prev_action, &ext_);
    transition_.tau = tau;
    transition_.reward = reward;
    transition_.obs = ext_.v;
    transition_.terminal = true;
    predictor_->update(transition_);
  }

 private:
  // [obs, previous] when delayed, else obs.
  void extend(const Observation& obs, const Vector& previous, Observation* out) const {
    out->u = obs.u;
    out->absorbing = obs.absorbing;
    if (delay_ == 0) {
      out->v = obs.v;
      return;
    }
    const Eigen::Index n = obs.v.size() + previous.size();
    if (out->v.size() != n) out->v.resize(n);
    out->v.head(obs.v.size()) = obs.v;
    out->v.tail(previous.size()) = previous;
  }

  Policy* policy_ = nullptr;
  Predictor* predictor_ = nullptr;
  double delay_ = 0, time_ = 0;
  Vector zeros_;
  Observation ext_;
  Transition transition_;
};

GRL_REGISTER_TYPE(DelayedTdAgent, "agent/delayed_td",
                  "Agent that learns from observed state transitions assuming non-integer values of control delay");

}  // namespace
}  // namespace grl
