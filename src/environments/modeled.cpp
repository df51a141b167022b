// environment/modeled and model/dynamical (environment facts 0.2, 0.3).
#include <cmath>
#include <iomanip>

#include "grl/core/component.h"
#include "grl/core/text.h"
#include "grl/environments/environment.h"
#include "grl/environments/rk4.h"
#include "grl/misc/exporter.h"
#include "grl/signals/signal.h"

namespace grl {
namespace {

// Integrates Dynamics with classic RK4 at a zero-order-hold actuation.
class DynamicalModel : public Model {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Double("control_step", "double.control_step", "Control step time", 0.05).min(0));
    config->push_back(CRP::Int("integration_steps", "Number of integration steps per control step", 5).min(1));
    config->push_back(CRP::Obj("dynamics", "dynamics", "Equations of motion"));
  }

  void configure(Configuration& config) override {
    control_step_ = config.get<double>("control_step");
    if (!(control_step_ > 0)) throw ConfigError("control_step must be positive", path());
    steps_ = config.get<int>("integration_steps");
    dynamics_ = &config.require<Dynamics>("dynamics");
    integrable_ = dynamic_cast<const Rk4Integrable*>(dynamics_);
  }

  // Scalar loops: the derivative was just written element by element, and vector loads of it
  // would stall on store forwarding (measured: 2x slower for small states).
#if defined(__GNUC__) && !defined(__clang__)
  __attribute__((optimize("no-tree-vectorize")))
#endif
  double step(const Vector& state, const Vector& actuation, Vector* next) override {
    const Eigen::Index n = state.size();
    *next = state;
    if (integrable_ != nullptr && integrable_->integrate(control_step_ / steps_, steps_, next->data(), n, actuation))
      return control_step_;
    if (k1_.size() != n) {
      k1_.resize(n);
      k2_.resize(n);
      k3_.resize(n);
      k4_.resize(n);
      tmp_.resize(n);
    }
    switch (n) {  // fixed sizes let the compiler unroll the vector arithmetic
      case 1: integrate<1>(next, actuation); break;
      case 2: integrate<2>(next, actuation); break;
      case 3: integrate<3>(next, actuation); break;
      case 4: integrate<4>(next, actuation); break;
      case 5: integrate<5>(next, actuation); break;
      case 6: integrate<6>(next, actuation); break;
      case 7: integrate<7>(next, actuation); break;
      case 8: integrate<8>(next, actuation); break;
      default: integrate<0>(next, actuation); break;
    }
    return control_step_;
  }

 private:
  // Classic RK4 with k_i = h f(.), in the facts' order of operations (so that the time
  // component accumulates exactly as in the reference). N = 0: any size.
  template <Eigen::Index N>
  void integrate(Vector* next, const Vector& actuation) {
    Vector& x = *next;
    const Eigen::Index n = N == 0 ? x.size() : N;
    const double h = control_step_ / steps_;
    double* xs = x.data();
    double* t = tmp_.data();
    double *k1 = k1_.data(), *k2 = k2_.data(), *k3 = k3_.data(), *k4 = k4_.data();
    for (int s = 0; s < steps_; ++s) {
      dynamics_->eval(x, actuation, &k1_);
      for (Eigen::Index i = 0; i < n; ++i) {
        k1[i] *= h;
        t[i] = xs[i] + k1[i] / 2;
      }
      dynamics_->eval(tmp_, actuation, &k2_);
      for (Eigen::Index i = 0; i < n; ++i) {
        k2[i] *= h;
        t[i] = xs[i] + k2[i] / 2;
      }
      dynamics_->eval(tmp_, actuation, &k3_);
      for (Eigen::Index i = 0; i < n; ++i) {
        k3[i] *= h;
        t[i] = xs[i] + k3[i];
      }
      dynamics_->eval(tmp_, actuation, &k4_);
      for (Eigen::Index i = 0; i < n; ++i) {
        k4[i] *= h;
        xs[i] += (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]) / 6;
      }
    }
  }

  Dynamics* dynamics_ = nullptr;
  const Rk4Integrable* integrable_ = nullptr;  // dynamics that integrate a control step themselves
  double control_step_ = 0.05;
  int steps_ = 5;
  Vector k1_, k2_, k3_, k4_, tmp_;
};

GRL_REGISTER_TYPE(DynamicalModel, "model/dynamical",
                  "State transition model that integrates equations of motion");

class ModeledEnvironment : public Environment {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Obj("model", "model", "Environment model"));
    config->push_back(CRP::Obj("task", "task", "Task to perform in the environment (should match model)"));
    config->push_back(CRP::Obj("exporter", "exporter",
                               "Optional exporter for transition log (supports time, state, "
                               "observation, action, reward, terminal)")
                          .optional());
    config->push_back(CRP::Int("discrete_time", "Return a step time of 1 instead of the control step", 1)
                          .range(0, 1));
    config->push_back(CRP::Provided("state", "signal/vector.state", "Current state of the model"));
  }

  void configure(Configuration& config) override {
    model_ = &config.require<Model>("model");
    task_ = &config.require<Task>("task");
    exporter_ = config.object<Exporter>("exporter");
    discrete_time_ = config.get<bool>("discrete_time");
    state_signal_ = create_component_as<VectorSignal>(*this, "signal/vector", "state");
    config.set("state", state_signal_.get());
    if (exporter_) {
      exporter_->init({"time", "state", "observation", "action", "reward", "terminal"});
    }
  }

  void reconfigure(const Configuration& config) override {
    if (config.get<std::string>("action", "") == "reset") {
      learn_time_ = 0;
      jerk_ = 0;
      test_started_once_[0] = test_started_once_[1] = false;
      state_signal_->clear();
    }
  }

  void start(int test, Observation* obs) override {
    test_ = test;
    task_->start(test, &state_);
    int terminal;
    task_->observe(state_, obs, &terminal);
    actuation_.setZero(task_action_dims());
    jerk_ = 0;
    time_ = 0;
    state_signal_->set(state_);
    if (exporter_) {
      exporter_->open(test ? "test" : "learn", test_started_once_[test ? 1 : 0]);
      test_started_once_[test ? 1 : 0] = true;
      export_row(obs->v, Vector::Zero(actuation_.size()), 0, 0);
    }
  }

  double step(const Vector& action, Observation* obs, double* reward, int* terminal) override {
    // The previous actuation is only read by the jerk statistic: swapping the buffers keeps it
    // without a copy (actuate() writes the whole actuation).
    prev_actuation_.swap(actuation_);
    // The first model step goes from the state at the start of the control step (state_) into
    // next_; after the swap next_ holds that start state, so a task that needs a single model
    // step per control step (all but the multi-step ones) costs no copy of the state.
    bool done = task_->actuate(state_, state_, action, &actuation_);
    double tau = model_->step(state_, actuation_, &next_);
    state_.swap(next_);
    const Vector* prev = &next_;
    if (!done) {
      prev_state_ = next_;
      prev = &prev_state_;
      for (int guard = 1; guard < 1000000 && !done; ++guard) {
        done = task_->actuate(prev_state_, state_, action, &actuation_);
        tau += model_->step(state_, actuation_, &next_);
        state_.swap(next_);
      }
    }
    task_->observe(state_, obs, terminal);
    task_->evaluate(*prev, action, state_, reward);
    if (prev_actuation_.size() == actuation_.size())
      jerk_ += (actuation_ - prev_actuation_).norm() * tau;
    time_ += tau;
    if (test_ == 0) learn_time_ += tau;
    state_signal_->set(state_);
    if (exporter_) export_row(obs->v, action, *reward, *terminal);
    return discrete_time_ ? 1.0 : tau;
  }

  void report(std::ostream& os) const override {
    os << ' ';
    text::put_fixed(os, learn_time_, 3, 15);
    os << ' ';
    text::put_fixed(os, jerk_, 3, 15);
  }
  void report_columns(std::vector<std::string>* names) const override {
    names->insert(names->end(), {"Learn sim time", "Jerk"});
  }

 private:
  Eigen::Index task_action_dims() const {
    const Value* v = task_->configuration().find("action_dims");
    return v ? static_cast<Eigen::Index>(std::get<int64_t>(*v)) : 0;
  }

  void export_row(const Vector& obs, const Vector& action, double reward, int terminal) {
    row_.resize(6);
    row_[0] = Vector::Constant(1, time_);
    row_[1] = state_;
    row_[2] = obs;
    row_[3] = action;
    row_[4] = Vector::Constant(1, reward);
    row_[5] = Vector::Constant(1, terminal);
    exporter_->write(row_);
  }

  Model* model_ = nullptr;
  Task* task_ = nullptr;
  Exporter* exporter_ = nullptr;
  bool discrete_time_ = true;
  std::unique_ptr<VectorSignal> state_signal_;
  Vector state_, next_, prev_state_, actuation_, prev_actuation_;
  std::vector<Vector> row_;
  double learn_time_ = 0, jerk_ = 0, time_ = 0;
  int test_ = 0;
  bool test_started_once_[2] = {false, false};
};

GRL_REGISTER_TYPE(ModeledEnvironment, "environment/modeled",
                  "Environment that uses a state transition model internally");

}  // namespace
}  // namespace grl
