// Sub-agents for the master agents (agent/master/*):
//   agent/sub/compartmentalized  confidence 1 inside the box [min, max] of observations, else 0
//   agent/sub/voluntary          the wrapped agent's action carries its confidence in element
//                                `dim`, which is removed from the action passed on; confidence()
//                                is the value of the agent's latest action (1 before it acted)
#include "grl/agents/agent.h"

namespace grl {
namespace {

class CompartmentalizedSubAgent : public SubAgent {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Vec("min", "vector.observation_min", "Minimum of compartment bounding box", Vector()).system());
    config->push_back(CRP::Vec("max", "vector.observation_max", "Maximum of compartment bounding box", Vector()).system());
    config->push_back(CRP::Obj("agent", "agent", "Sub agent"));
  }

  void configure(Configuration& config) override {
    min_ = config.get<Vector>("min");
    max_ = config.get<Vector>("max");
    agent_ = &config.require<Agent>("agent");
    if (min_.size() != max_.size()) {
      throw ConfigError("'min' has " + std::to_string(min_.size()) + " elements but 'max' has " +
                            std::to_string(max_.size()),
                        path());
    }
  }

  double confidence(const Observation& obs) override {
    if (obs.v.size() != min_.size()) {
      throw ConfigError("the compartment has " + std::to_string(min_.size()) + " dimensions but the observation has " +
                            std::to_string(obs.v.size()),
                        path());
    }
    return (obs.v.array() >= min_.array()).all() && (obs.v.array() <= max_.array()).all() ? 1.0 : 0.0;
  }

  void start(const Observation& obs, Action* action) override { agent_->start(obs, action); }
  void step(double tau, const Observation& obs, double reward, Action* action) override {
    agent_->step(tau, obs, reward, action);
  }
  void end(double tau, const Observation& obs, double reward) override { agent_->end(tau, obs, reward); }
  void report(std::ostream& os) const override { agent_->report(os); }
  void report_columns(std::vector<std::string>* names) const override { agent_->report_columns(names); }

 private:
  Vector min_, max_;
  Agent* agent_ = nullptr;
};

GRL_REGISTER_TYPE(CompartmentalizedSubAgent, "agent/sub/compartmentalized",
                  "Sub agent that is valid in a fixed state-space region");

class VoluntarySubAgent : public SubAgent {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("dim", "Action dimension that indicates confidence", 0));
    config->push_back(CRP::Obj("agent", "agent", "Sub agent"));
  }

  void configure(Configuration& config) override {
    dim_ = config.get<int64_t>("dim");
    agent_ = &config.require<Agent>("agent");
  }

  void reconfigure(const Configuration& config) override {
    if (config.get<std::string>("action", "") == "reset") confidence_ = 1;
  }

  double confidence(const Observation& obs) override { return confidence_; }

  void start(const Observation& obs, Action* action) override {
    agent_->start(obs, &inner_);
    split(action);
  }
  void step(double tau, const Observation& obs, double reward, Action* action) override {
    agent_->step(tau, obs, reward, &inner_);
    split(action);
  }
  void end(double tau, const Observation& obs, double reward) override { agent_->end(tau, obs, reward); }
  void report(std::ostream& os) const override { agent_->report(os); }
  void report_columns(std::vector<std::string>* names) const override { agent_->report_columns(names); }

 private:
  void split(Action* action) {
    const Eigen::Index n = inner_.v.size();
    if (dim_ >= n) {
      throw ConfigError("'dim' is " + std::to_string(dim_) + " but the agent's action has " + std::to_string(n) +
                            " elements",
                        path());
    }
    confidence_ = inner_.v[dim_];
    if (action->v.size() != n - 1) action->v.resize(n - 1);
    action->v.head(dim_) = inner_.v.head(dim_);
    action->v.tail(n - 1 - dim_) = inner_.v.tail(n - 1 - dim_);
    action->type = inner_.type;
    action->logp = inner_.logp;
  }

  int64_t dim_ = 0;
  Agent* agent_ = nullptr;
  Action inner_;
  double confidence_ = 1;
};

GRL_REGISTER_TYPE(VoluntarySubAgent, "agent/sub/voluntary", "Sub agent that has confidence as part of the action");

}  // namespace
}  // namespace grl
