// environment/sandbox: an environment around a SandboxModel, whose state lives inside the model
// (non-Markov from the outside); otherwise it behaves like environment/modeled (facts 0.2).
#include "grl/environments/sandbox.h"

#include "grl/core/component.h"
#include "grl/core/text.h"
#include "grl/environments/environment.h"
#include "grl/misc/exporter.h"
#include "grl/signals/signal.h"

namespace grl {
namespace {

class SandboxEnvironment : public Environment {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Obj("model", "sandbox_model", "Environment model"));
    config->push_back(
        CRP::Obj("task", "task", "Task to perform in the environment (should match model)"));
    config->push_back(CRP::Obj("exporter", "exporter",
                               "Optional exporter for transition log (supports time, state, "
                               "observation, action, reward, terminal)")
                          .optional());
    config->push_back(
        CRP::Int("discrete_time", "Return a step time of 1 instead of the control step", 1)
            .range(0, 1));
    config->push_back(CRP::Provided("state", "signal/vector.state", "Current state of the model"));
  }

  void configure(Configuration& config) override {
    model_ = &config.require<SandboxModel>("model");
    task_ = &config.require<Task>("task");
    exporter_ = config.object<Exporter>("exporter");
    discrete_time_ = config.get<bool>("discrete_time");
    state_signal_ = create_component_as<VectorSignal>(*this, "signal/vector", "state");
    config.set("state", state_signal_.get());
    if (exporter_)
      exporter_->init({"time", "state", "observation", "action", "reward", "terminal"});
  }

  void reconfigure(const Configuration& config) override {
    if (config.get<std::string>("action", "") == "reset") {
      learn_time_ = 0;
      opened_[0] = opened_[1] = false;
      state_signal_->clear();
    }
  }

  void start(int test, Observation* obs) override {
    test_ = test;
    task_->start(test, &hint_);
    model_->start(test, hint_, &state_);
    int terminal;
    task_->observe(state_, obs, &terminal);
    time_ = 0;
    state_signal_->set(state_);
    if (exporter_) {
      exporter_->open(test ? "test" : "learn", opened_[test ? 1 : 0]);
      opened_[test ? 1 : 0] = true;
      const Value* dims = task_->configuration().find("action_dims");
      const Eigen::Index n = dims ? static_cast<Eigen::Index>(std::get<int64_t>(*dims)) : 0;
      export_row(*obs, Vector::Zero(n), 0, 0);
    }
  }

  double step(const Vector& action, Observation* obs, double* reward, int* terminal) override {
    prev_state_ = state_;
    double tau = 0;
    for (int guard = 0; guard < 1000000; ++guard) {
      const bool done = task_->actuate(prev_state_, state_, action, &actuation_);
      tau += model_->step(actuation_, &state_);
      if (done) break;
    }
    task_->observe(state_, obs, terminal);
    task_->evaluate(prev_state_, action, state_, reward);
    time_ += tau;
    if (test_ == 0) learn_time_ += tau;
    state_signal_->set(state_);
    if (exporter_) export_row(*obs, action, *reward, *terminal);
    return discrete_time_ ? 1.0 : tau;
  }

  void report(std::ostream& os) const override {
    os << ' ';
    text::put_fixed(os, learn_time_, 3, 15);
  }
  void report_columns(std::vector<std::string>* names) const override { names->push_back("Learn sim time"); }

 private:
  void export_row(const Observation& obs, const Vector& action, double reward, int terminal) {
    row_.resize(6);
    row_[0] = Vector::Constant(1, time_);
    row_[1] = state_;
    row_[2] = obs.v;
    row_[3] = action;
    row_[4] = Vector::Constant(1, reward);
    row_[5] = Vector::Constant(1, terminal);
    exporter_->write(row_);
  }

  SandboxModel* model_ = nullptr;
  Task* task_ = nullptr;
  Exporter* exporter_ = nullptr;
  bool discrete_time_ = true, opened_[2] = {false, false};
  std::unique_ptr<VectorSignal> state_signal_;
  Vector hint_, state_, prev_state_, actuation_;
  std::vector<Vector> row_;
  double learn_time_ = 0, time_ = 0;
  int test_ = 0;
};

GRL_REGISTER_TYPE(SandboxEnvironment, "environment/sandbox", "Non-Markov environment");

}  // namespace
}  // namespace grl
