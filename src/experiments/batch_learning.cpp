// experiment/batch_learning (config facts 4.2): learning from randomly sampled experience.
//
// Each batch draws `batch_size` transitions: an observation uniformly in [observation_min,
// observation_max] and an action uniformly in [action_min, action_max] - or, if the optional
// `discretizer` is given, uniformly among its points (what a discrete-action learner needs: with
// tile coding, actions drawn from the box blur the values of the discrete actions); the task inverts the
// observation to a state (it must support inversion), the model takes one control step (with the
// task's actuation, as environment/modeled does), and the task observes and evaluates the result.
// The predictor learns from each transition; the next action of a non-absorbing transition is
// drawn the same way (random behaviour: off-policy predictors ignore it). Then
// predictor.finalize() and one test episode with the test agent from the task's test start
// (task.start(1)). Output line per batch: batch index, transitions learned from so far, test
// return, test episode time, plus the test agent's report; written to <output>-<run><identity>.txt
// when `output` is set. Step times given to predictor and agent are 1 with discrete_time (as
// environment/modeled's default), else the model's control step. Everything is reset between runs.
#include <chrono>
#include <climits>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <thread>

#include "grl/agents/agent.h"
#include "grl/core/component.h"
#include "grl/core/io.h"
#include "grl/core/pause.h"
#include "grl/core/stop.h"
#include "grl/core/text.h"
#include "grl/core/tree.h"
#include "grl/discretizers/discretizer.h"
#include "grl/environments/environment.h"
#include "grl/experiments/experiment.h"
#include "grl/predictors/predictor.h"
#include "grl/signals/signal.h"

namespace grl {
namespace {

using Clock = std::chrono::steady_clock;

void ensure_parent_directory(const std::string& file) {
  const std::filesystem::path parent = std::filesystem::path(file).parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec) throw Error("cannot create output directory '" + parent.string() + "': " + ec.message());
}

class BatchLearningExperiment : public Experiment {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("runs", "Number of separate learning runs to perform", 1).min(1));
    config->push_back(CRP::Int("batches", "Number of batches per learning run (0 = unlimited)", 0));
    config->push_back(CRP::Int("batch_size", "Number of transitions per batch", 1000).min(1));
    config->push_back(CRP::Int("rate", "Test trial control step frequency in Hz (0 = as fast as possible)", 0).online());
    config->push_back(CRP::Str("output", "Output base filename", ""));
    config->push_back(CRP::Int("discrete_time", "Step time 1 instead of the control step", 1).range(0, 1));
    config->push_back(CRP::Obj("model", "model", "Model in which the task is set"));
    config->push_back(CRP::Obj("task", "task", "Task to be solved"));
    config->push_back(CRP::Obj("predictor", "predictor", "Learner"));
    config->push_back(CRP::Obj("test_agent", "agent", "Agent to use in test trials after each batch"));
    config->push_back(CRP::Vec("observation_min", "vector.observation_min", "Lower limit for observations", Vector()).system());
    config->push_back(CRP::Vec("observation_max", "vector.observation_max", "Upper limit for observations", Vector()).system());
    config->push_back(CRP::Vec("action_min", "vector.action_min", "Lower limit for actions", Vector()).system());
    config->push_back(CRP::Vec("action_max", "vector.action_max", "Upper limit for actions", Vector()).system());
    config->push_back(CRP::Obj("discretizer", "discretizer.action",
                               "Optional: draw actions uniformly among its points instead of from the action box")
                          .optional());
    config->push_back(CRP::Provided("state", "signal/vector.state", "Current observed state of the environment"));
  }

  void configure(Configuration& config) override {
    runs_ = config.get<int64_t>("runs");
    batches_ = config.get<int64_t>("batches");
    batch_size_ = config.get<int64_t>("batch_size");
    rate_ = config.get<int64_t>("rate");
    output_ = config.get<std::string>("output");
    discrete_time_ = config.get<bool>("discrete_time");
    model_ = &config.require<Model>("model");
    task_ = &config.require<Task>("task");
    predictor_ = &config.require<Predictor>("predictor");
    test_agent_ = &config.require<Agent>("test_agent");
    obs_min_ = config.get<Vector>("observation_min");
    obs_max_ = config.get<Vector>("observation_max");
    action_min_ = config.get<Vector>("action_min");
    action_max_ = config.get<Vector>("action_max");
    check_box(obs_min_, obs_max_, "observation");
    check_box(action_min_, action_max_, "action");
    discretizer_ = config.object<Discretizer>("discretizer");
    state_ = create_component_as<VectorSignal>(*this, "signal/vector", "state");
    config.set("state", state_.get());
  }

  void reconfigure(const Configuration& config) override {
    if (config.has("rate")) rate_ = config.get<int64_t>("rate");
    if (config.has("identity")) identity_ = config.get<std::string>("identity");
  }

  Vector run() override {
    const LearningScope learning;  // visualizers read the models only at pause points
    if (!output_.empty() && tree() != nullptr) {
      ensure_parent_directory(output_);
      write_file_atomically(output_ + identity_ + ".yaml", tree()->dump());
    }
    std::vector<double> curve;
    for (int64_t rr = 0; rr < runs_ && !stop_requested(); ++rr) curve = run_once(rr);
    Vector c(static_cast<Eigen::Index>(curve.size()));
    for (size_t i = 0; i < curve.size(); ++i) c[static_cast<Eigen::Index>(i)] = curve[i];
    return c;
  }

 private:
  void check_box(const Vector& min, const Vector& max, const std::string& what) const {
    if (min.size() == 0) throw ConfigError("'" + what + "_min' is empty: give the " + what + " box", path());
    if (min.size() != max.size()) {
      throw ConfigError("'" + what + "_min' has " + std::to_string(min.size()) + " elements but '" + what +
                            "_max' has " + std::to_string(max.size()),
                        path());
    }
    if ((max.array() < min.array()).any()) throw ConfigError("'" + what + "_max' is below '" + what + "_min'", path());
  }

  std::vector<std::string> columns() const {
    std::vector<std::string> names = {"Batch", "Transitions", "Test reward", "Test time"};
    test_agent_->report_columns(&names);
    return names;
  }

  std::vector<double> run_once(int64_t rr) {
    reset(rr);
    const std::vector<std::string> names = columns();
    AtomicOutputFile out;
    if (!output_.empty()) {
      const std::string file = output_ + "-" + std::to_string(rr) + identity_ + ".txt";
      ensure_parent_directory(file);
      out.open(file);
      out.write(column_header(names, true) + "\n");
    }
    std::vector<double> curve;
    Progress progress;
    progress.path = path() + identity_;
    progress.run = rr;
    progress.runs = runs_;
    progress.episodes = batches_;
    progress.columns = names;
    for (int64_t bb = 0; (batches_ == 0 || bb < batches_) && !stop_requested(); ++bb) {
      for (int64_t ii = 0; ii < batch_size_; ++ii) {
        learn_random_transition();
        pause_point();  // one learned transition is a step
      }
      predictor_->finalize();
      double reward = 0, time = 0;
      test_episode(&reward, &time);
      if (stop_requested()) break;
      std::ostringstream line;
      line << std::setw(15) << bb << ' ' << std::setw(15) << (bb + 1) * batch_size_ << ' ' << std::fixed
           << std::setprecision(3) << std::setw(15) << reward << ' ' << std::setw(15) << time;
      test_agent_->report(line);
      out.write(line.str() + "\n");
      curve.push_back(reward);
      progress.episode = bb + 1;
      progress.steps = (bb + 1) * batch_size_;
      progress.test = true;
      progress.reported = true;
      progress.reward = reward;
      progress.last_reported = reward;
      progress.line = line.str();
      progress.trial = bb;
      publish_progress(progress);
    }
    out.commit();
    return curve;
  }

  void draw(const Vector& min, const Vector& max, Vector* out) {
    if (out->size() != min.size()) out->resize(min.size());
    for (Eigen::Index i = 0; i < min.size(); ++i) (*out)[i] = rng().uniform(min[i], max[i]);
  }

  void draw_action(Vector* out) {
    if (discretizer_ == nullptr) {
      draw(action_min_, action_max_, out);
      return;
    }
    const std::vector<Vector>& points = discretizer_->options(obs_.v);
    if (points.empty()) throw ConfigError("the discretizer offers no actions", path());
    *out = points[static_cast<size_t>(rng().integer(points.size()))];
  }

  // One model step from `state` under `action`, with the task's actuation; returns the time.
  double advance(const Vector& action) {
    prev_state_ = state_vec_;
    double tau = 0;
    for (int guard = 0; guard < 1000000; ++guard) {
      const bool done = task_->actuate(prev_state_, state_vec_, action, &actuation_);
      tau += model_->step(state_vec_, actuation_, &next_);
      state_vec_.swap(next_);
      if (done) break;
    }
    return tau;
  }

  void learn_random_transition() {
    draw(obs_min_, obs_max_, &obs_.v);
    if (!task_->invert(obs_, &state_vec_)) {
      throw ConfigError("Task does not support inversion (" + task_->type_name() +
                            " cannot turn an observation into a state)",
                        path());
    }
    draw_action(&t_.prev_action);
    t_.prev_obs = obs_.v;
    const double tau = advance(t_.prev_action);
    int terminal = 0;
    task_->observe(state_vec_, &next_obs_, &terminal);
    task_->evaluate(prev_state_, t_.prev_action, state_vec_, &t_.reward);
    t_.obs = next_obs_.v;
    t_.terminal = terminal == kAbsorbing;
    if (!t_.terminal) draw_action(&t_.action);
    t_.tau = discrete_time_ ? 1.0 : tau;
    predictor_->update(t_);
  }

  void test_episode(double* total_reward, double* total_time) {
    task_->start(1, &state_vec_);
    int terminal = 0;
    task_->observe(state_vec_, &obs_, &terminal);
    state_->set(state_vec_);
    test_agent_->start(obs_, &action_);
    *total_reward = 0;
    *total_time = 0;
    auto next_tick = Clock::now();
    while (terminal == kContinue && !stop_requested()) {
      const double tau = advance(action_.v);
      task_->observe(state_vec_, &obs_, &terminal);
      double reward = 0;
      task_->evaluate(prev_state_, action_.v, state_vec_, &reward);
      *total_reward += reward;
      const double step_time = discrete_time_ ? 1.0 : tau;
      *total_time += step_time;
      state_->set(state_vec_);
      if (terminal == kAbsorbing) {
        test_agent_->end(step_time, obs_, reward);
      } else {
        test_agent_->step(step_time, obs_, reward, &action_);
      }
      pause_point();
      if (rate_ > 0) {
        next_tick += std::chrono::microseconds(1000000 / rate_);
        std::this_thread::sleep_until(next_tick);
      }
    }
  }

  int64_t runs_ = 1, batches_ = 0, batch_size_ = 1000, rate_ = 0;
  bool discrete_time_ = true;
  std::string output_, identity_;
  Model* model_ = nullptr;
  Task* task_ = nullptr;
  Predictor* predictor_ = nullptr;
  Agent* test_agent_ = nullptr;
  Discretizer* discretizer_ = nullptr;
  Vector obs_min_, obs_max_, action_min_, action_max_;
  std::unique_ptr<VectorSignal> state_;
  Vector state_vec_, prev_state_, next_, actuation_;
  Observation obs_, next_obs_;
  Action action_;
  Transition t_;
};

GRL_REGISTER_TYPE(BatchLearningExperiment, "experiment/batch_learning",
                  "Batch learning experiment using randomly sampled experience");

}  // namespace
}  // namespace grl
