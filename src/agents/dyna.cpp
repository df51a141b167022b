// agent/dyna (manual A.4, algorithm facts B.11): learns from real transitions and from transitions
// simulated with an observation model.
//
// A real step acts with `policy`, updates `predictor` and `model_predictor` (which learns the
// model) with the real transition and then plans: synchronously (threads = 0) every call starts a
// fresh simulated episode from a start observation drawn uniformly from a FIFO buffer of the last
// 1000 real episode starts and runs `planning_steps` model steps with `model_agent`
// (start/step/end), restarting on an absorbing state, a failed (empty) prediction, or after
// `planning_horizon` steps. With threads = 0 the results are deterministic.
// threads > 0: planning overlaps the environment's step. start() and step() hand planning_steps
// model steps to `threads` background threads and return; every call first waits until the steps
// handed out before are done, and end() waits for its own, so the planning never runs at the same
// time as the agent's own learning. The experiment sends the message {action: pause} at the end
// of every episode (also one that ends without an absorbing state), which waits too: no planning
// runs while anything else - a test agent sharing the representation, a save - uses the shared
// objects. The threads take one model step at a time under a lock; which thread takes which step
// depends on timing, so results can differ between runs.
// The model agent must not share a predictor (trace) with the real agent; sharing the
// representation is the point. report() adds: average real reward per step, average planning
// reward per step, planning steps so far.
#include <condition_variable>
#include <iomanip>
#include <mutex>
#include <thread>

#include "grl/agents/agent.h"
#include "grl/core/component.h"
#include "grl/core/pause.h"
#include "grl/observation_models/observation_model.h"
#include "grl/policies/policy.h"
#include "grl/predictors/predictor.h"
#include "grl/signals/signal.h"

namespace grl {
namespace {

class DynaAgent : public Agent {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("planning_steps", "Number of planning steps per control step", 1));
    config->push_back(CRP::Int("planning_horizon", "Planning episode length", 100).min(1));
    config->push_back(CRP::Int("threads", "Threads used for planning (0 = synchronous planning)", 0).range(0, 64));
    config->push_back(CRP::Obj("policy", "mapping/policy", "Control policy"));
    config->push_back(CRP::Obj("predictor", "predictor", "Value function predictor"));
    config->push_back(CRP::Obj("model", "observation_model", "Observation model used for planning"));
    config->push_back(CRP::Obj("model_predictor", "predictor/model", "Model predictor").optional());
    config->push_back(CRP::Obj("model_agent", "agent", "Agent used for planning episodes"));
    config->push_back(CRP::Provided("state", "signal/vector.state", "Current observed state of planning"));
  }

  ~DynaAgent() override { stop_threads(); }

  void configure(Configuration& config) override {
    planning_steps_ = config.get<int64_t>("planning_steps");
    horizon_ = config.get<int64_t>("planning_horizon");
    threads_ = config.get<int>("threads");
    policy_ = &config.require<Policy>("policy");
    predictor_ = &config.require<Predictor>("predictor");
    model_ = &config.require<ObservationModel>("model");
    model_predictor_ = config.object<Predictor>("model_predictor");
    model_agent_ = &config.require<Agent>("model_agent");
    if (model_agent_ == this) throw ConfigError("model_agent must be another agent", path());
    state_ = create_component_as<VectorSignal>(*this, "signal/vector", "state");
    config.set("state", state_.get());
  }

  void reconfigure(const Configuration& config) override {
    if (threads_ > 0 && config.get<std::string>("action", "") == "pause") {
      std::unique_lock<std::mutex> lock(mutex_);
      wait_for_planning(&lock);
    }
    if (config.get<std::string>("action", "") == "reset") {
      stop_threads();
      starts_.clear();
      next_start_ = 0;
      real_reward_ = planning_reward_ = 0;
      real_steps_ = planned_ = 0;
      planning_ = false;
      state_->clear();
    }
  }

  void start(const Observation& obs, Action* action) override {
    if (threads_ > 0 && workers_.empty()) start_threads();
    std::unique_lock<std::mutex> lock(mutex_, std::defer_lock);
    if (threads_ > 0) {
      lock.lock();
      wait_for_planning(&lock);
    }
    predictor_->finalize();
    if (model_predictor_) model_predictor_->finalize();
    if (starts_.size() < kStarts) {
      starts_.push_back(obs.v);
    } else {
      starts_[next_start_] = obs.v;
      next_start_ = (next_start_ + 1) % kStarts;
    }
    time_ = 0;
    policy_->act(time_, obs, action);
    transition_.prev_obs = obs.v;
    transition_.prev_action = action->v;
    if (threads_ > 0) release_planning();
  }

  void step(double tau, const Observation& obs, double reward, Action* action) override {
    {
      std::unique_lock<std::mutex> lock(mutex_, std::defer_lock);
      if (threads_ > 0) {
        lock.lock();
        wait_for_planning(&lock);
      }
      time_ += tau;
      policy_->act(time_, obs, action);
      transition_.tau = tau;
      transition_.reward = reward;
      transition_.obs = obs.v;
      transition_.action = action->v;
      transition_.terminal = false;
      learn(reward);
      transition_.prev_obs.swap(transition_.obs);
      transition_.prev_action = action->v;
      if (threads_ > 0) release_planning();
    }
    if (threads_ == 0) plan();
  }

  void end(double tau, const Observation& obs, double reward) override {
    {
      std::unique_lock<std::mutex> lock(mutex_, std::defer_lock);
      if (threads_ > 0) {
        lock.lock();
        wait_for_planning(&lock);
      }
      transition_.tau = tau;
      transition_.reward = reward;
      transition_.obs = obs.v;
      transition_.terminal = true;
      learn(reward);
      if (threads_ > 0) {
        release_planning();
        wait_for_planning(&lock);
      }
    }
    if (threads_ == 0) plan();
  }

  void report(std::ostream& os) const override {
    std::lock_guard<std::mutex> lock(mutex_);
    os << ' ' << std::setw(15) << std::fixed << std::setprecision(3)
       << (real_steps_ ? real_reward_ / static_cast<double>(real_steps_) : 0.0) << ' ' << std::setw(15)
       << (planned_ ? planning_reward_ / static_cast<double>(planned_) : 0.0) << ' ' << std::setw(15) << planned_;
  }
  void report_columns(std::vector<std::string>* names) const override {
    names->insert(names->end(), {"Real reward", "Model reward", "Planned steps"});
  }

 private:
  static constexpr size_t kStarts = 1000;

  void learn(double reward) {
    predictor_->update(transition_);
    if (model_predictor_) model_predictor_->update(transition_);
    real_reward_ += reward;
    ++real_steps_;
  }

  // Synchronous planning: a fresh simulated episode of planning_steps model steps.
  void plan() {
    planning_ = false;
    for (int64_t i = 0; i < planning_steps_; ++i) {
      planning_step();
      inner_pause_point();  // (the planning threads of threads > 0 hold no learning scope)
    }
  }

  void begin_planning_episode() {
    planning_ = false;
    if (starts_.empty()) return;
    sim_.v = starts_[static_cast<size_t>(rng().integer(starts_.size()))];
    sim_time_ = 0;
    sim_steps_ = 0;
    model_agent_->start(sim_, &sim_action_);
    planning_ = true;
  }

  void planning_step() {
    if (!planning_ || sim_steps_ >= horizon_) begin_planning_episode();
    if (!planning_) return;
    double reward = 0;
    int terminal = 0;
    const double tau = model_->step(sim_, sim_action_.v, &sim_next_, &reward, &terminal);
    ++planned_;
    ++sim_steps_;
    if (sim_next_.v.size() == 0) {
      planning_ = false;
      return;
    }
    planning_reward_ += reward;
    sim_time_ += tau;
    if (terminal == 2) {
      model_agent_->end(tau, sim_next_, reward);
      planning_ = false;
    } else {
      model_agent_->step(tau, sim_next_, reward, &sim_action_);
    }
    sim_.v.swap(sim_next_.v);
    state_->set(sim_.v);
  }

  // threads > 0, with mutex_ held: hand planning_steps model steps to the threads, or wait until
  // they are done.
  void release_planning() {
    pending_ = planning_steps_;
    if (pending_ > 0) work_.notify_all();
  }
  void wait_for_planning(std::unique_lock<std::mutex>* lock) {
    idle_.wait(*lock, [this] { return pending_ == 0 || !running_; });
  }

  void start_threads() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      running_ = true;
      pending_ = 0;
    }
    for (int t = 0; t < threads_; ++t) {
      workers_.emplace_back([this] {
        std::unique_lock<std::mutex> lock(mutex_);
        while (true) {
          work_.wait(lock, [this] { return !running_ || pending_ > 0; });
          if (!running_) break;
          planning_step();
          if (--pending_ == 0) idle_.notify_all();
          // Let the real agent and the other threads in between model steps.
          lock.unlock();
          std::this_thread::yield();
          lock.lock();
        }
      });
    }
  }

  void stop_threads() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      running_ = false;
      pending_ = 0;
    }
    work_.notify_all();
    idle_.notify_all();
    for (std::thread& t : workers_) t.join();
    workers_.clear();
  }

  int64_t planning_steps_ = 1, horizon_ = 100;
  int threads_ = 0;
  Policy* policy_ = nullptr;
  Predictor* predictor_ = nullptr;
  ObservationModel* model_ = nullptr;
  Predictor* model_predictor_ = nullptr;
  Agent* model_agent_ = nullptr;
  std::unique_ptr<VectorSignal> state_;
  double time_ = 0, sim_time_ = 0;
  Transition transition_;
  std::vector<Vector> starts_;
  size_t next_start_ = 0;
  bool planning_ = false;
  int64_t sim_steps_ = 0;
  Observation sim_, sim_next_;
  Action sim_action_;
  double real_reward_ = 0, planning_reward_ = 0;
  int64_t real_steps_ = 0, planned_ = 0;
  mutable std::mutex mutex_;
  std::condition_variable work_, idle_;
  std::vector<std::thread> workers_;
  bool running_ = false;   // guarded by mutex_
  int64_t pending_ = 0;    // model steps handed to the threads and not yet taken; guarded by mutex_
};

GRL_REGISTER_TYPE(DynaAgent, "agent/dyna", "Agent that learns from both observed and predicted state transitions");

}  // namespace
}  // namespace grl
