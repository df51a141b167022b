// Master agents: several sub-agents share the control of one system.
//
// Choosing masters (sub-agents of type agent/sub/*, which state a confidence):
//   agent/master/exclusive   the most confident sub-agent acts (the first on ties)
//   agent/master/random      a sub-agent drawn with probability proportional to its confidence
//                            (uniformly if none is confident)
//   agent/master/predicated  agent1 always runs; its action is executed with probability equal to
//                            its confidence (clipped to [0, 1]), otherwise agent2 acts
// A sub-agent that does not act keeps its episode open, as an option in a semi-MDP: when it acts
// again it is stepped with the time elapsed since it last acted and the rewards of that interval,
// discounted to its last action, R = sum_k gamma^(t_k / control_step) r_k (t_k = time since its
// last action at which r_k started); at an absorbing end every sub-agent that acted in the
// episode receives end() with its own interval. A sub-agent is started the first time it acts in
// an episode. Use the same gamma as the sub-agents' predictors, and control_step = the step time
// the environment reports (1 with discrete time).
//
// Sequential masters (any agents):
//   agent/master/sequential           agent1 suggests an action a1 from the observation; agent2
//                                     sees [observation, a1] and gives the executed action
//   agent/master/sequential/additive  the same, executing clip(a1 + a2, output_min, output_max)
// Both agents learn from every step. The optional exporter logs time, observation,
// suggested_action, action, reward and terminal (one row at the start, one per step).
//
// All masters pass every executed transition to the optional `predictor` (e.g. a model learner).
#include <cmath>

#include "grl/agents/agent.h"
#include "grl/misc/exporter.h"
#include "grl/predictors/predictor.h"

namespace grl {
namespace {

// Feeds the executed transitions to the optional predictor.
class TransitionLog {
 public:
  void configure(Predictor* predictor) { predictor_ = predictor; }
  void start(const Observation& obs, const Vector& action) {
    if (!predictor_) return;
    predictor_->finalize();
    t_.prev_obs = obs.v;
    t_.prev_action = action;
  }
  void step(double tau, const Observation& obs, double reward, const Vector& action) {
    if (!predictor_) return;
    t_.tau = tau;
    t_.reward = reward;
    t_.obs = obs.v;
    t_.action = action;
    t_.terminal = false;
    predictor_->update(t_);
    t_.prev_obs.swap(t_.obs);
    t_.prev_action = action;
  }
  void end(double tau, const Observation& obs, double reward) {
    if (!predictor_) return;
    t_.tau = tau;
    t_.reward = reward;
    t_.obs = obs.v;
    t_.terminal = true;
    predictor_->update(t_);
  }

 private:
  Predictor* predictor_ = nullptr;
  Transition t_;
};

class ChoosingMaster : public Agent {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Double("gamma", "Discount rate", 0.97).range(0, 1));
    config->push_back(CRP::Double("control_step", "double.control_step",
                                  "Characteristic step time on which gamma is defined", 1)
                          .min(0));
    config->push_back(CRP::Obj("predictor", "predictor", "Optional (model) predictor").optional());
    config->push_back(CRP::Obj("agent1", "agent/sub", "First subagent"));
    config->push_back(CRP::Obj("agent2", "agent/sub", "Second subagent"));
  }

  void configure(Configuration& config) override {
    gamma_ = config.get<double>("gamma");
    control_step_ = config.get<double>("control_step");
    if (!(control_step_ > 0)) throw ConfigError("'control_step' must be positive", path());
    log_.configure(config.object<Predictor>("predictor"));
    agents_ = {&config.require<SubAgent>("agent1"), &config.require<SubAgent>("agent2")};
    slots_.assign(agents_.size(), Slot());
  }

  void start(const Observation& obs, Action* action) override {
    for (Slot& s : slots_) s = Slot();
    act(obs, action);
    log_.start(obs, action->v);
  }

  void step(double tau, const Observation& obs, double reward, Action* action) override {
    accumulate(tau, reward);
    act(obs, action);
    log_.step(tau, obs, reward, action->v);
  }

  void end(double tau, const Observation& obs, double reward) override {
    accumulate(tau, reward);
    for (size_t i = 0; i < agents_.size(); ++i)
      if (slots_[i].started) agents_[i]->end(slots_[i].elapsed, obs, slots_[i].reward);
    log_.end(tau, obs, reward);
  }

  // The sub-agent that acted last (for tests and reports).
  size_t active() const { return active_; }

 protected:
  // Which sub-agent acts at `obs`; may already have run agents (predicated).
  virtual size_t choose(const Observation& obs) = 0;

  // Starts or steps sub-agent i with its interval; the action goes to `action`.
  void run(size_t i, const Observation& obs, Action* action) {
    Slot& s = slots_[i];
    if (s.started) {
      agents_[i]->step(s.elapsed, obs, s.reward, action);
    } else {
      agents_[i]->start(obs, action);
      s.started = true;
    }
    s.elapsed = 0;
    s.reward = 0;
  }

  void act(const Observation& obs, Action* action) {
    chosen_action_ = nullptr;
    active_ = choose(obs);
    if (chosen_action_ == nullptr) {
      run(active_, obs, action);
    } else {
      *action = *chosen_action_;
    }
  }

  std::vector<SubAgent*> agents_;
  const Action* chosen_action_ = nullptr;  // set by choose() when it already ran the agent

 private:
  struct Slot {
    bool started = false;
    double elapsed = 0, reward = 0;
  };

  void accumulate(double tau, double reward) {
    for (Slot& s : slots_) {
      if (!s.started) continue;
      const double t = s.elapsed / control_step_;
      s.reward += (t == 0 ? 1.0 : std::pow(gamma_, t)) * reward;
      s.elapsed += tau;
    }
  }

  double gamma_ = 0.97, control_step_ = 1;
  TransitionLog log_;
  std::vector<Slot> slots_;
  size_t active_ = 0;
};

class ExclusiveMaster : public ChoosingMaster {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) { ChoosingMaster::request(role, config); }

 protected:
  size_t choose(const Observation& obs) override {
    size_t best = 0;
    double best_confidence = -kInf;
    for (size_t i = 0; i < agents_.size(); ++i) {
      const double c = agents_[i]->confidence(obs);
      if (c > best_confidence) {
        best_confidence = c;
        best = i;
      }
    }
    return best;
  }
};

GRL_REGISTER_TYPE(ExclusiveMaster, "agent/master/exclusive", "Master agent that selects one sub-agent to execute",
                  "agent/master");

class RandomMaster : public ChoosingMaster {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) { ChoosingMaster::request(role, config); }

 protected:
  size_t choose(const Observation& obs) override {
    confidence_.resize(agents_.size());
    double total = 0;
    for (size_t i = 0; i < agents_.size(); ++i) {
      confidence_[i] = std::max(0.0, agents_[i]->confidence(obs));
      total += confidence_[i];
    }
    if (total <= 0) return static_cast<size_t>(rng().integer(agents_.size()));
    const double r = rng().uniform() * total;
    double cumulative = 0;
    for (size_t i = 0; i < agents_.size(); ++i) {
      cumulative += confidence_[i];
      if (r < cumulative) return i;
    }
    return agents_.size() - 1;
  }

 private:
  std::vector<double> confidence_;
};

GRL_REGISTER_TYPE(RandomMaster, "agent/master/random", "Master agent that chooses sub-agents randomly");

class PredicatedMaster : public ChoosingMaster {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) { ChoosingMaster::request(role, config); }

 protected:
  size_t choose(const Observation& obs) override {
    run(0, obs, &first_);
    const double c = std::clamp(agents_[0]->confidence(obs), 0.0, 1.0);
    if (rng().uniform() < c) {
      chosen_action_ = &first_;
      return 0;
    }
    return 1;
  }

 private:
  Action first_;
};

GRL_REGISTER_TYPE(PredicatedMaster, "agent/master/predicated",
                  "Master agent in which execution is predicated on preceding agent confidence");

class SequentialMaster : public Agent {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Obj("predictor", "predictor", "Optional (model) predictor").optional());
    config->push_back(CRP::Obj("agent1", "agent", "First subagent, providing the suggested action"));
    config->push_back(CRP::Obj("agent2", "agent", "Second subagent, providing the final action"));
    config->push_back(CRP::Obj("exporter", "exporter",
                               "Optional exporter for transition log (supports time, observation, "
                               "suggested_action, action, reward, terminal)")
                          .optional());
  }

  void configure(Configuration& config) override {
    log_.configure(config.object<Predictor>("predictor"));
    agent1_ = &config.require<Agent>("agent1");
    agent2_ = &config.require<Agent>("agent2");
    exporter_ = config.object<Exporter>("exporter");
    if (exporter_) exporter_->init({"time", "observation", "suggested_action", "action", "reward", "terminal"});
  }

  void reconfigure(const Configuration& config) override {
    if (config.get<std::string>("action", "") == "reset") exporter_opened_ = false;
  }

  void start(const Observation& obs, Action* action) override {
    time_ = 0;
    agent1_->start(obs, &suggested_);
    augment(obs);
    agent2_->start(augmented_, &second_);
    combine(action);
    log_.start(obs, action->v);
    if (exporter_) {
      exporter_->open("", exporter_opened_);
      exporter_opened_ = true;
      export_row(obs, action->v, 0, 0);
    }
  }

  void step(double tau, const Observation& obs, double reward, Action* action) override {
    time_ += tau;
    agent1_->step(tau, obs, reward, &suggested_);
    augment(obs);
    agent2_->step(tau, augmented_, reward, &second_);
    combine(action);
    log_.step(tau, obs, reward, action->v);
    export_row(obs, action->v, reward, 0);
  }

  void end(double tau, const Observation& obs, double reward) override {
    time_ += tau;
    agent1_->end(tau, obs, reward);
    augment(obs);
    agent2_->end(tau, augmented_, reward);
    log_.end(tau, obs, reward);
    export_row(obs, Vector(), reward, 2);
  }

  void report(std::ostream& os) const override {
    agent1_->report(os);
    agent2_->report(os);
  }
  void report_columns(std::vector<std::string>* names) const override {
    agent1_->report_columns(names);
    agent2_->report_columns(names);
  }

 protected:
  virtual void combine(Action* action) { *action = second_; }

  Action suggested_, second_;

 private:
  void augment(const Observation& obs) {
    augmented_.u = obs.u;
    augmented_.absorbing = obs.absorbing;
    const Eigen::Index n = obs.v.size() + suggested_.v.size();
    if (augmented_.v.size() != n) augmented_.v.resize(n);
    augmented_.v.head(obs.v.size()) = obs.v;
    augmented_.v.tail(suggested_.v.size()) = suggested_.v;
  }

  void export_row(const Observation& obs, const Vector& action, double reward, int terminal) {
    if (!exporter_) return;
    row_.resize(6);
    row_[0] = Vector::Constant(1, time_);
    row_[1] = obs.v;
    row_[2] = suggested_.v;
    row_[3] = action;
    row_[4] = Vector::Constant(1, reward);
    row_[5] = Vector::Constant(1, terminal);
    exporter_->write(row_);
  }

  Agent* agent1_ = nullptr;
  Agent* agent2_ = nullptr;
  Exporter* exporter_ = nullptr;
  bool exporter_opened_ = false;
  TransitionLog log_;
  Observation augmented_;
  std::vector<Vector> row_;
  double time_ = 0;
};

GRL_REGISTER_TYPE(SequentialMaster, "agent/master/sequential", "Master agent that executes sub-agents sequentially");

class AdditiveSequentialMaster : public SequentialMaster {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    SequentialMaster::request(role, config);
    config->push_back(CRP::Vec("output_min", "vector.action_min", "Lower limit on outputs", Vector()).system());
    config->push_back(CRP::Vec("output_max", "vector.action_max", "Upper limit on outputs", Vector()).system());
  }

  void configure(Configuration& config) override {
    SequentialMaster::configure(config);
    min_ = config.get<Vector>("output_min");
    max_ = config.get<Vector>("output_max");
    if (min_.size() != max_.size()) {
      throw ConfigError("'output_min' has " + std::to_string(min_.size()) + " elements but 'output_max' has " +
                            std::to_string(max_.size()),
                        path());
    }
  }

 protected:
  void combine(Action* action) override {
    if (suggested_.v.size() != second_.v.size()) {
      throw ConfigError("agent1 gives " + std::to_string(suggested_.v.size()) + " action elements but agent2 gives " +
                            std::to_string(second_.v.size()),
                        path());
    }
    action->v = suggested_.v + second_.v;
    if (min_.size() == action->v.size()) action->v = action->v.cwiseMax(min_).cwiseMin(max_);
    action->type = second_.type == ActionType::kExploratory || suggested_.type == ActionType::kExploratory
                       ? ActionType::kExploratory
                       : ActionType::kGreedy;
  }

 private:
  Vector min_, max_;
};

GRL_REGISTER_TYPE(AdditiveSequentialMaster, "agent/master/sequential/additive",
                  "Additive master agent that executes sub-agents sequentially and adds their outputs");

}  // namespace
}  // namespace grl
