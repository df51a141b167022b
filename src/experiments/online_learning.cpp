// experiment/online_learning (config facts 4.1, algorithm facts B.9): episodes of interaction,
// with a test episode after every `test_interval` learning episodes.
#include <chrono>
#include <climits>
#include <cmath>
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
#include "grl/environments/environment.h"
#include "grl/experiments/experiment.h"
#include "grl/misc/exporter.h"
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

class OnlineLearningExperiment : public Experiment {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Int("runs", "Number of separate learning runs to perform", 1).min(1));
    config->push_back(CRP::Int("run_offset", "Index of the first run", 0));
    config->push_back(CRP::Int("trials", "Number of episodes per learning run (0 = unlimited)", 0));
    config->push_back(CRP::Int("steps", "Number of steps per learning run (0 = unlimited)", 0));
    config->push_back(CRP::Int("rate", "Control step frequency in Hz (0 = as fast as possible)", 0).online());
    config->push_back(CRP::Int("test_interval", "Number of episodes in between test trials (-1 = no tests)", -1)
                          .range(-1, INT_MAX));
    config->push_back(CRP::Int("test_trials", "Number of test episodes per test trial (averaged)", 1).min(1));
    config->push_back(CRP::Str("output", "Output base filename", ""));
    config->push_back(CRP::Obj("environment", "environment", "Environment in which the agent acts"));
    config->push_back(CRP::Obj("agent", "agent", "Agent"));
    config->push_back(CRP::Obj("test_agent", "agent", "Agent to use in test trials").optional());
    config->push_back(CRP::Obj("exporter", "exporter",
                               "Optional exporter for the episode log (supports time, observation, "
                               "action, reward, terminal)")
                          .optional());
    config->push_back(CRP::Str("load_file", "Load policy filename ($run is replaced by the run index)", ""));
    config->push_back(CRP::Str("save_every", "Save policy to 'output' at the end of event", "never")
                          .options({"never", "run", "test", "trial"}));
    config->push_back(CRP::Provided("state", "signal/vector.observation", "Current observed state of the environment"));
    config->push_back(CRP::Provided("action", "signal/vector.action", "Current action applied to the environment"));
    config->push_back(CRP::Provided("curve", "signal/vector", "Learning curve"));
  }

  void configure(Configuration& config) override {
    runs_ = config.get<int64_t>("runs");
    run_offset_ = config.get<int64_t>("run_offset");
    trials_ = config.get<int64_t>("trials");
    steps_ = config.get<int64_t>("steps");
    rate_ = config.get<int64_t>("rate");
    test_interval_ = config.get<int64_t>("test_interval");
    test_trials_ = config.get<int64_t>("test_trials");
    output_ = config.get<std::string>("output");
    environment_ = &config.require<Environment>("environment");
    agent_ = &config.require<Agent>("agent");
    test_agent_ = config.object<Agent>("test_agent");
    exporter_ = config.object<Exporter>("exporter");
    load_file_ = config.get<std::string>("load_file");
    save_every_ = config.get<std::string>("save_every");
    if (test_interval_ >= 0 && test_agent_ == nullptr) {
      throw ConfigError("test_interval is " + std::to_string(test_interval_) +
                            " but no test_agent is given (set test_interval to -1 for no tests)",
                        path());
    }
    state_ = create_component_as<VectorSignal>(*this, "signal/vector", "state");
    action_ = create_component_as<VectorSignal>(*this, "signal/vector", "action");
    curve_ = create_component_as<VectorSignal>(*this, "signal/vector", "curve");
    config.set("state", state_.get());
    config.set("action", action_.get());
    config.set("curve", curve_.get());
    if (exporter_) exporter_->init({"time", "observation", "action", "reward", "terminal"});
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
    for (int64_t rr = run_offset_; rr < run_offset_ + runs_ && !stop_requested(); ++rr) {
      curve = run_once(rr);
    }
    Vector c(static_cast<Eigen::Index>(curve.size()));
    for (size_t i = 0; i < curve.size(); ++i) c[static_cast<Eigen::Index>(i)] = curve[i];
    return c;
  }

 private:
  static const Configuration& pause_message() {
    static const Configuration message{{"action", std::string("pause")}};
    return message;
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
    if (!load_file_.empty()) {
      std::string file = load_file_;
      for (size_t pos; (pos = file.find("$run")) != std::string::npos;)
        file.replace(pos, 4, std::to_string(rr));
      agent_->walk(Configuration{{"action", std::string("load")}, {"file", file + "-"}});
    }
    if (exporter_) {
      exporter_->open("test", false);
      exporter_->open("learn", false);
    }

    const auto run_start = Clock::now();
    std::vector<double> curve;
    Progress progress;
    progress.path = path() + identity_;
    progress.run = rr - run_offset_;
    progress.runs = runs_;
    progress.episodes = trials_;
    progress.steps_limit = steps_;
    progress.columns = names;
    int64_t ss = 0;
    double ema[4] = {kNaN, kNaN, kNaN, kNaN};
    for (int64_t tt = 0; (trials_ == 0 || tt < trials_) && (steps_ == 0 || ss < steps_) && !stop_requested(); ++tt) {
      const bool test = test_interval_ >= 0 && tt % (test_interval_ + 1) == test_interval_;
      double reward = 0, time = 0;
      if (test) {
        for (int64_t st = 0; st < test_trials_ && !stop_requested(); ++st) {
          double r, t;
          episode(test_agent_, static_cast<int>(st + 1), &ss, &r, &t);
          reward += r;
          time += t;
        }
        reward /= static_cast<double>(test_trials_);
        time /= static_cast<double>(test_trials_);
      } else {
        episode(agent_, 0, &ss, &reward, &time);
      }
      if (stop_requested()) break;  // an interrupted episode is not reported
      progress.episode = tt + 1;
      progress.steps = ss;
      progress.test = test;
      progress.reward = reward;
      progress.reported = test || test_interval_ < 0;
      progress.line.clear();
      progress.trial = -1;
      if (progress.reported) {
        const int64_t trial = test_interval_ < 0 ? tt : tt + 1 - (tt + 1) / (test_interval_ + 1);
        const double wall = std::chrono::duration<double>(Clock::now() - run_start).count();
        // One stream for every row (a stream's construction costs as much as a row's numbers);
        // reports set the format flags they use.
        std::ostringstream& line = line_;
        line.str(std::string());
        line.clear();
        text::put_int(line, trial, 15);
        line << ' ';
        text::put_int(line, ss, 15);
        for (double v : {reward, time, time != 0 ? reward / time : 0.0, wall}) {
          line << ' ';
          text::put_fixed(line, v, 3, 15);
        }
        agent_->report(line);
        environment_->report(line);
        progress.line = line.str();
        progress.trial = trial;
        out.write(progress.line + "\n");
        curve.push_back(reward);
        progress.last_reported = reward;
        update_curve(reward, time, ema);
      }
      publish_progress(progress);
      if (!output_.empty()) {
        if (save_every_ == "trial" || (save_every_ == "test" && test)) {
          save(output_ + "-run" + std::to_string(rr) + "-trial" + std::to_string(tt) + "-");
        }
      }
    }
    if (!output_.empty() && save_every_ == "run") save(output_ + "-run" + std::to_string(rr) + "-");
    out.commit();
    return curve;
  }

  void episode(Agent* agent, int test, int64_t* ss, double* total_reward, double* total_time) {
    environment_->start(test, &obs_);
    check_finite(obs_.v, 0, "start observation");
    agent->start(obs_, &act_);
    state_->set(obs_.v);
    export_row(0, obs_.v, act_.v, 0, 0);
    *total_reward = 0;
    *total_time = 0;
    int terminal = kContinue;
    auto next_tick = Clock::now();
    for (int64_t k = 1; terminal == kContinue && !stop_requested(); ++k) {
      action_->set(act_.v);
      double reward = 0;
      const double tau = environment_->step(act_.v, &obs_, &reward, &terminal);
      if (!std::isfinite(reward)) check_reward(reward, k);
      if (!obs_.v.allFinite()) check_finite(obs_.v, k, "observation");
      *total_reward += reward;
      *total_time += tau;
      state_->set(obs_.v);
      export_row(*total_time, obs_.v, act_.v, reward, terminal);
      if (obs_.v.size() > 0) {
        if (terminal == kAbsorbing) {
          agent->end(tau, obs_, reward);
        } else {
          agent->step(tau, obs_, reward, &act_);
        }
      }
      if (test == 0) ++*ss;
      pause_point();  // the step is over: visualizers may read the models
      if (rate_ > 0) {
        next_tick += std::chrono::microseconds(1000000 / rate_);
        std::this_thread::sleep_until(next_tick);
      }
    }
    // The episode is over, also when it ended without an absorbing state (no end() call): agents
    // with background work (agent/dyna with threads) finish it before anything else - a test
    // agent sharing their objects, a save - runs.
    agent->walk(pause_message());
  }

  void check_finite(const Vector& v, int64_t step, const char* what) const {
    if (v.allFinite()) return;
    throw NumericError(environment_->path(), std::string(what) + " is not finite at step " +
                                                 std::to_string(step) + ": " + text::format_vector(v));
  }

  void check_reward(double reward, int64_t step) const {
    throw NumericError(environment_->path(), "reward is not finite at step " + std::to_string(step) +
                                                 ": " + text::format_double(reward));
  }

  void export_row(double time, const Vector& obs, const Vector& action, double reward, int terminal) {
    if (exporter_ == nullptr) return;
    row_.resize(5);
    row_[0] = Vector::Constant(1, time);
    row_[1] = obs;
    row_[2] = action;
    row_[3] = Vector::Constant(1, reward);
    row_[4] = Vector::Constant(1, terminal);
    exporter_->write(row_);
  }

  void update_curve(double reward, double time, double* ema) {
    const double rps = time != 0 ? reward / time : 0;
    auto blend = [](double& e, double x, double a) { e = std::isnan(e) ? x : (1 - a) * e + a * x; };
    blend(ema[0], reward, 0.1);
    blend(ema[1], reward, 0.01);
    blend(ema[2], rps, 0.1);
    blend(ema[3], rps, 0.01);
    Vector c(6);
    c << reward, ema[0], ema[1], rps, ema[2], ema[3];
    curve_->set(c);
  }

  void save(const std::string& prefix) {
    ensure_parent_directory(prefix + "x");
    agent_->walk(Configuration{{"action", std::string("save")}, {"file", prefix}});
  }

  // The six columns of the facts, then those the agent's and the environment's reports append.
  std::vector<std::string> columns() const {
    std::vector<std::string> names = {"Trial", "Steps", "Episode reward", "Episode time", "Reward/s", "Wall time"};
    agent_->report_columns(&names);
    environment_->report_columns(&names);
    return names;
  }

  int64_t runs_ = 1, run_offset_ = 0, trials_ = 0, steps_ = 0, rate_ = 0, test_interval_ = -1,
          test_trials_ = 1;
  std::string output_, load_file_, save_every_, identity_;
  Environment* environment_ = nullptr;
  Agent* agent_ = nullptr;
  Agent* test_agent_ = nullptr;
  Exporter* exporter_ = nullptr;
  std::unique_ptr<VectorSignal> state_, action_, curve_;
  Observation obs_;
  Action act_;
  std::vector<Vector> row_;
  std::ostringstream line_;
};

GRL_REGISTER_TYPE(OnlineLearningExperiment, "experiment/online_learning",
                  "Interactive learning experiment");

}  // namespace
}  // namespace grl
