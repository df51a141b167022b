// solver/agent (manual V.1): solves by letting a learning agent practise on the model. Every
// solve() runs `steps` simulated steps with `agent`, in episodes of at most `horizon` steps that
// start at `start` (or, when `start` is empty, at the observation solve() is given) and restart
// after an absorbing state or a failed (empty) prediction. The provided `state` signal carries the
// current simulated observation.
#include "grl/agents/agent.h"
#include "grl/core/component.h"
#include "grl/core/pause.h"
#include "grl/observation_models/observation_model.h"
#include "grl/signals/signal.h"
#include "grl/solvers/solver.h"

namespace grl {
namespace {

class AgentSolver : public Solver {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("steps", "Number of planning steps before solution is returned", 0));
    config->push_back(CRP::Int("horizon", "Planning episode length", 100).min(1));
    config->push_back(CRP::Vec("start", "Starting state for planning", Vector()));
    config->push_back(CRP::Obj("model", "observation_model", "Observation model used for planning"));
    config->push_back(CRP::Obj("agent", "agent", "Agent used for planning episodes"));
    config->push_back(CRP::Provided("state", "signal/vector.state", "Current observed state of planning"));
  }

  void configure(Configuration& config) override {
    steps_ = config.get<int64_t>("steps");
    horizon_ = config.get<int64_t>("horizon");
    start_ = config.get<Vector>("start");
    model_ = &config.require<ObservationModel>("model");
    agent_ = &config.require<Agent>("agent");
    state_ = create_component_as<VectorSignal>(*this, "signal/vector", "state");
    config.set("state", state_.get());
  }

  bool solve(const Observation& obs) override {
    const Vector& start = start_.size() ? start_ : obs.v;
    if (start.size() == 0) throw ConfigError("solver/agent needs a 'start' state or an observation", path());
    int64_t t = horizon_;
    bool running = false;
    for (int64_t s = 0; s < steps_; ++s) {
      if (!running || t >= horizon_) {
        obs_.v = start;
        agent_->start(obs_, &action_);
        running = true;
        t = 0;
      }
      double reward = 0;
      int terminal = 0;
      const double tau = model_->step(obs_, action_.v, &next_, &reward, &terminal);
      ++t;
      if (next_.v.size() == 0) {
        running = false;
        inner_pause_point();
        continue;
      }
      if (terminal == 2) {
        agent_->end(tau, next_, reward);
        running = false;
      } else {
        agent_->step(tau, next_, reward, &action_);
      }
      obs_.v.swap(next_.v);
      state_->set(obs_.v);
      inner_pause_point();
    }
    return true;
  }

 private:
  int64_t steps_ = 0, horizon_ = 100;
  Vector start_;
  ObservationModel* model_ = nullptr;
  Agent* agent_ = nullptr;
  std::unique_ptr<VectorSignal> state_;
  Observation obs_, next_;
  Action action_;
};

GRL_REGISTER_TYPE(AgentSolver, "solver/agent", "Solver that uses a simulated agent");

}  // namespace
}  // namespace grl
