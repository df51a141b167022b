// Environments (RL-Glue style), and the pieces of a modeled environment: a Model that advances
// the state, Dynamics that give its derivative, and a Task that defines start states,
// observations, rewards and termination (environment facts, section 0).
#pragma once

#include <ostream>

#include "grl/core/configurable.h"

namespace grl {

class Environment : public Configurable {
 public:
  // Starts an episode. `test` is 0 for learning episodes and >= 1 for test episodes.
  virtual void start(int test, Observation* obs) = 0;
  // Applies `action` for one control step. Returns the step duration tau (1 for discrete time).
  // `terminal`: 0 continue, 1 timeout (non-absorbing), 2 absorbing.
  virtual double step(const Vector& action, Observation* obs, double* reward, int* terminal) = 0;
  // Appends extra columns to the experiment's output line.
  virtual void report(std::ostream& os) const {}
  // Appends the names of the columns report() writes, in order (for the output's header line).
  virtual void report_columns(std::vector<std::string>* names) const {}
};

// Equations of motion: the state derivative. State vectors carry time as their last element
// (derivative 1).
class Dynamics : public Configurable {
 public:
  virtual void eval(const Vector& state, const Vector& actuation, Vector* xd) const = 0;
};

// Advances the state by one control step. Returns the elapsed time.
class Model : public Configurable {
 public:
  virtual double step(const Vector& state, const Vector& actuation, Vector* next) = 0;
};

class Task : public Configurable {
 public:
  // Draws the start state (time = 0) for an episode; `test` as in Environment::start.
  virtual void start(int test, Vector* state) = 0;
  // The observation of `state`, and whether it ends the episode (0, 1 timeout, 2 absorbing).
  virtual void observe(const Vector& state, Observation* obs, int* terminal) const = 0;
  // The reward of the transition state --action--> next.
  virtual void evaluate(const Vector& state, const Vector& action, const Vector& next,
                        double* reward) const = 0;
  // Turns an agent action into the actuation applied to the model (default: unchanged). Returns
  // true when the agent must choose a new action after this model step.
  virtual bool actuate(const Vector& prev, const Vector& state, const Vector& action,
                       Vector* actuation) const {
    *actuation = action;
    return true;
  }
  // The state corresponding to an observation (for model-based methods); false if unsupported.
  virtual bool invert(const Observation& obs, Vector* state, double time = 0) const {
    return false;
  }
  // Hessian of the reward with respect to [state, action] (for LQR/iLQG); false if unknown.
  virtual bool reward_hessian(const Vector& state, const Vector& action, Matrix* hessian) const {
    return false;
  }
  virtual void report(std::ostream& os) const {}

  // Declares the provided observation/action/reward ranges every task publishes.
  static void request(const std::string& role, ConfigurationRequest* config);

 protected:
  // Publishes the ranges declared by request() (call from configure).
  void provide(Configuration& config, const Vector& observation_min, const Vector& observation_max,
               const Vector& action_min, const Vector& action_max, double reward_min,
               double reward_max);
};

}  // namespace grl
