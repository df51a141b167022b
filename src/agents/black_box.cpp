// agent/black_box (manual A.1, algorithm facts B.11): direct policy search. Each candidate of the
// optimiser is run for `episodes` consecutive (learning) episodes; its fitness is the sum of the
// rewards of those episodes, reported when the next candidate's first episode starts. Candidates
// are taken in order, cycling through the population.
//
// The candidate's parameters are set on the prototype policy only while this agent acts; between
// calls the prototype holds the optimiser's best parameters, so a test agent that acts with the
// same policy (e.g. agent/fixed with policy: <agent>/optimizer/policy) runs the best candidate so
// far even when a test episode falls in the middle of an evaluation.
#include "grl/agents/agent.h"
#include "grl/optimizers/optimizer.h"
#include "grl/policies/policy.h"

namespace grl {
namespace {

class BlackBoxAgent : public Agent {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("episodes", "Number of episodes to evaluate policy", 1).min(1));
    config->push_back(CRP::Obj("optimizer", "optimizer", "Policy optimizer"));
  }

  void configure(Configuration& config) override {
    episodes_ = config.get<int64_t>("episodes");
    optimizer_ = &config.require<Optimizer>("optimizer");
  }

  void reconfigure(const Configuration& config) override {
    if (config.get<std::string>("action", "") == "reset") {
      index_ = 0;
      episode_ = 0;
      fitness_ = 0;
    }
  }

  void start(const Observation& obs, Action* action) override {
    if (episode_ == episodes_) {
      optimizer_->report(index_, fitness_);
      index_ = (index_ + 1) % optimizer_->size();
      episode_ = 0;
      fitness_ = 0;
    }
    ++episode_;
    time_ = 0;
    act(obs, action);
  }

  void step(double tau, const Observation& obs, double reward, Action* action) override {
    fitness_ += reward;
    time_ += tau;
    act(obs, action);
  }

  void end(double tau, const Observation& obs, double reward) override { fitness_ += reward; }

  void report(std::ostream& os) const override {}

 private:
  void act(const Observation& obs, Action* action) {
    ParameterizedPolicy& policy = optimizer_->policy();
    policy.set_params(optimizer_->candidate(index_));
    policy.act(time_, obs, action);
    policy.set_params(optimizer_->best());
  }

  int64_t episodes_ = 1, episode_ = 0;
  size_t index_ = 0;
  double fitness_ = 0, time_ = 0;
  Optimizer* optimizer_ = nullptr;
};

GRL_REGISTER_TYPE(BlackBoxAgent, "agent/black_box", "Agent that learns from the cumulative reward of complete rollouts");

}  // namespace
}  // namespace grl
