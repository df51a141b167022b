// agent/solver (manual A.17, algorithm facts B.11): acts with a policy that a model-based solver
// computes.
//
// interval N > 0: a full solve() at the start of every N-th episode (the first included), from the
// episode's first observation; resolve(time, obs) at every step (model-predictive warm start for
// trajectory optimisers). The optional predictor learns from the observed transitions (e.g.
// predictor/model training the model the solver uses), as in agent/td.
// interval 0: solving runs asynchronously in a background thread, over and over from the latest
// observation, while the agent acts; the policy and predictor are shared under a mutex. Results
// then depend on thread timing; use interval >= 1 for reproducible runs.
#include <atomic>
#include <mutex>
#include <thread>

#include "grl/agents/agent.h"
#include "grl/policies/policy.h"
#include "grl/predictors/predictor.h"
#include "grl/solvers/solver.h"

namespace grl {
namespace {

class SolverAgent : public Agent {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("interval", "Episodes between successive solutions (0=asynchronous)", 1));
    config->push_back(CRP::Obj("policy", "mapping/policy", "Control policy"));
    config->push_back(CRP::Obj("predictor", "predictor", "Optional (model) predictor").optional());
    config->push_back(CRP::Obj("solver", "solver", "Model-based solver"));
  }

  ~SolverAgent() override { stop_thread(); }

  void configure(Configuration& config) override {
    interval_ = config.get<int64_t>("interval");
    policy_ = &config.require<Policy>("policy");
    predictor_ = config.object<Predictor>("predictor");
    solver_ = &config.require<Solver>("solver");
  }

  void reconfigure(const Configuration& config) override {
    if (config.get<std::string>("action", "") == "reset") {
      stop_thread();
      episodes_ = 0;
    }
  }

  void start(const Observation& obs, Action* action) override {
    std::unique_lock<std::mutex> lock(mutex_, std::defer_lock);
    if (interval_ == 0) {
      if (!thread_.joinable()) start_thread(obs);
      lock.lock();
      latest_ = obs;
    } else if (episodes_ % interval_ == 0) {
      solver_->solve(obs);
    }
    ++episodes_;
    if (predictor_) predictor_->finalize();
    time_ = 0;
    policy_->act(time_, obs, action);
    transition_.prev_obs = obs.v;
    transition_.prev_action = action->v;
  }

  void step(double tau, const Observation& obs, double reward, Action* action) override {
    std::unique_lock<std::mutex> lock(mutex_, std::defer_lock);
    if (interval_ == 0) {
      lock.lock();
      latest_ = obs;
    }
    time_ += tau;
    learn(tau, obs, reward, false);
    if (interval_ != 0) solver_->resolve(time_, obs);
    policy_->act(time_, obs, action);
    transition_.action = action->v;
    if (predictor_) predictor_->update(transition_);
    transition_.prev_obs.swap(transition_.obs);
    transition_.prev_action = action->v;
  }

  void end(double tau, const Observation& obs, double reward) override {
    std::unique_lock<std::mutex> lock(mutex_, std::defer_lock);
    if (interval_ == 0) lock.lock();
    learn(tau, obs, reward, true);
    if (predictor_) predictor_->update(transition_);
  }

 private:
  void learn(double tau, const Observation& obs, double reward, bool terminal) {
    transition_.tau = tau;
    transition_.reward = reward;
    transition_.obs = obs.v;
    transition_.terminal = terminal;
  }

  void start_thread(const Observation& obs) {
    latest_ = obs;
    running_ = true;
    thread_ = std::thread([this] {
      while (running_) {
        {
          std::lock_guard<std::mutex> lock(mutex_);
          solver_->solve(latest_);
        }
        std::this_thread::yield();  // let the acting thread take the lock
      }
    });
  }

  void stop_thread() {
    running_ = false;
    if (thread_.joinable()) thread_.join();
  }

  int64_t interval_ = 1, episodes_ = 0;
  Policy* policy_ = nullptr;
  Predictor* predictor_ = nullptr;
  Solver* solver_ = nullptr;
  double time_ = 0;
  Transition transition_;
  Observation latest_;
  std::mutex mutex_;
  std::thread thread_;
  std::atomic<bool> running_{false};
};

GRL_REGISTER_TYPE(SolverAgent, "agent/solver", "Agent that successively solves learned models of the environment");

}  // namespace
}  // namespace grl
