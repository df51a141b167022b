// Sandbox models keep their own (possibly non-Markov) internal state between steps; the
// environment/sandbox drives one with a task, like environment/modeled drives a Model.
#pragma once

#include "grl/environments/environment.h"

namespace grl {

class SandboxModel : public Configurable {
 public:
  // Starts an episode from the task's start state `hint`; writes the model's state to `state`.
  virtual void start(int test, const Vector& hint, Vector* state) = 0;
  // Advances the internal state by one control step under `actuation`; returns the elapsed time.
  virtual double step(const Vector& actuation, Vector* next) = 0;
};

}  // namespace grl
