// observation_model/fixed (manual M.2, algorithm facts B.11): the environment's own model and
// task used for planning. step(obs, a): the task inverts the observation into a state (at time
// 0), actuates the model for one control step exactly as environment/modeled does, observes the
// next state and evaluates the reward. The returned step time follows environment/modeled: 1 with
// `discrete_time` (the default), else the model's elapsed time.
#include "grl/environments/environment.h"
#include "grl/observation_models/observation_model.h"

namespace grl {
namespace {

class FixedObservationModel : public ObservationModel {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Double("jacobian_step", "Step size for Jacobian estimation", 0.001).range(1e-12, 1e6));
    config->push_back(CRP::Obj("model", "model", "Environment model"));
    config->push_back(CRP::Obj("task", "task", "Task to perform in the environment (should match model)"));
    config->push_back(CRP::Int("discrete_time", "Return a step time of 1 instead of the control step", 1)
                          .range(0, 1));
  }

  void configure(Configuration& config) override {
    jacobian_step_ = config.get<double>("jacobian_step");
    model_ = &config.require<Model>("model");
    task_ = &config.require<Task>("task");
    discrete_time_ = config.get<bool>("discrete_time");
    Vector state;
    Observation probe;
    probe.v = Vector::Zero(1);
    // Fail at configuration time rather than at the first planning step.
    const Value* dims = task_->configuration().find("observation_dims");
    if (dims && std::holds_alternative<int64_t>(*dims)) probe.v = Vector::Zero(std::get<int64_t>(*dims));
    if (!task_->invert(probe, &state, 0)) {
      throw ConfigError("task " + task_->type_name() +
                            " cannot invert observations into states, which observation_model/fixed needs",
                        path());
    }
  }

  double step(const Observation& obs, const Vector& action, Observation* next, double* reward,
              int* terminal) override {
    if (!task_->invert(obs, &state_, 0)) {
      next->v.resize(0);
      return 0;
    }
    current_ = state_;
    double tau = 0;
    for (int guard = 0; guard < 1000000; ++guard) {
      const bool done = task_->actuate(state_, current_, action, &actuation_);
      tau += model_->step(current_, actuation_, &next_);
      current_.swap(next_);
      if (done) break;
    }
    task_->observe(current_, next, terminal);
    task_->evaluate(state_, action, current_, reward);
    return discrete_time_ ? 1.0 : tau;
  }

  bool reward_hessian(const Observation& obs, const Vector& action, Matrix* hessian) override {
    if (!task_->invert(obs, &state_, 0)) return false;
    if (task_->reward_hessian(state_, action, hessian)) return true;
    return ObservationModel::reward_hessian(obs, action, hessian);
  }

  double jacobian_step() const override { return jacobian_step_; }

 private:
  Model* model_ = nullptr;
  Task* task_ = nullptr;
  double jacobian_step_ = 0.001;
  bool discrete_time_ = true;
  Vector state_, current_, next_, actuation_;
};

GRL_REGISTER_TYPE(FixedObservationModel, "observation_model/fixed",
                  "Observation model based on known state transition model");

}  // namespace
}  // namespace grl
