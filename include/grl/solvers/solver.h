// Solvers compute a policy from a model (manual appendix V): solver/vi (value iteration over a
// state grid), solver/agent (simulated episodes with a learning agent), solver/lqr (linear
// quadratic regulator around an operating point) and solver/ilqg (iterative LQG trajectory
// optimisation). agent/solver calls them.
#pragma once

#include "grl/core/configurable.h"

namespace grl {

class Solver : public Configurable {
 public:
  // A full solution. `obs` is the current observation: the start of the trajectory for
  // trajectory optimisers, ignored by the others. Returns false if no solution was found.
  virtual bool solve(const Observation& obs) = 0;
  // Called at every control step with the time within the episode (model-predictive warm start).
  // The default does nothing.
  virtual bool resolve(double time, const Observation& obs) { return false; }
};

}  // namespace grl
