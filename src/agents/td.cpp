// agent/td and agent/fixed (algorithm facts B.7).
#include "grl/agents/agent.h"
#include "grl/policies/policy.h"
#include "grl/predictors/predictor.h"

namespace grl {
namespace {

// Learns from the observed transitions with a predictor while acting with a policy.
class TdAgent : public Agent {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Obj("policy", "mapping/policy", "Control policy"));
    config->push_back(CRP::Obj("predictor", "predictor", "Value function predictor"));
  }

  void configure(Configuration& config) override {
    policy_ = &config.require<Policy>("policy");
    predictor_ = &config.require<Predictor>("predictor");
  }

  void start(const Observation& obs, Action* action) override {
    predictor_->finalize();
    time_ = 0;
    policy_->act(time_, obs, action);
    transition_.prev_obs = obs.v;
    transition_.prev_action = action->v;
  }

  void step(double tau, const Observation& obs, double reward, Action* action) override {
    time_ += tau;
    policy_->act(time_, obs, action);
    transition_.tau = tau;
    transition_.reward = reward;
    transition_.obs = obs.v;
    transition_.action = action->v;
    transition_.terminal = false;
    policy_->chosen_read(&transition_.next_read);
    predictor_->update(transition_);
    transition_.prev_obs.swap(transition_.obs);
    transition_.prev_action = action->v;
  }

  void end(double tau, const Observation& obs, double reward) override {
    transition_.tau = tau;
    transition_.reward = reward;
    transition_.obs = obs.v;
    transition_.terminal = true;
    transition_.next_read = {};
    predictor_->update(transition_);
  }

 private:
  Policy* policy_ = nullptr;
  Predictor* predictor_ = nullptr;
  double time_ = 0;
  Transition transition_;
};

GRL_REGISTER_TYPE(TdAgent, "agent/td", "Agent that learns from observed state transitions");

// Acts with a fixed policy; learns nothing.
class FixedAgent : public Agent {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Obj("policy", "mapping/policy", "Control policy"));
  }

  void configure(Configuration& config) override { policy_ = &config.require<Policy>("policy"); }

  void start(const Observation& obs, Action* action) override {
    time_ = 0;
    policy_->act(time_, obs, action);
  }

  void step(double tau, const Observation& obs, double reward, Action* action) override {
    time_ += tau;
    policy_->act(time_, obs, action);
  }

  void end(double tau, const Observation& obs, double reward) override {}

 private:
  Policy* policy_ = nullptr;
  double time_ = 0;
};

GRL_REGISTER_TYPE(FixedAgent, "agent/fixed", "Fixed-policy agent");

}  // namespace
}  // namespace grl
