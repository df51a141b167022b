// Observation models predict the outcome of an action from an observation, for planning and
// model-based learning (manual appendix M): observation_model/fixed (the environment's own model
// and task), observation_model/approximated and observation_model/fixed_reward (learned
// transitions). Used by mapping/policy/value/v, mapping/displacement, agent/dyna, the solvers,
// the full predictors and the tree-search policies.
#pragma once

#include "grl/core/configurable.h"

namespace grl {

class ObservationModel : public Configurable {
 public:
  // Predicts applying `action` at `obs`: the next observation, the reward and the terminal code
  // (0 continue, 1 timeout, 2 absorbing). Returns the step time tau. When no prediction can be
  // made (e.g. an unvisited region of a learned model) next->v is left empty and 0 is returned.
  virtual double step(const Observation& obs, const Vector& action, Observation* next,
                      double* reward, int* terminal) = 0;

  // Linearisation at (obs, action) by central differences of step() (algorithm facts B.11):
  // column j of `jacobian` (n x (n+m), n = observation and m = action dimensions) is
  // (f(z + h/2 e_j) - f(z - h/2 e_j)) / h with z = [obs, action] and h = jacobian_step();
  // `reward_gradient` (optional, n+m) is the same difference of the predicted reward. False if a
  // prediction fails.
  virtual bool linearize(const Observation& obs, const Vector& action, Matrix* jacobian,
                         Vector* reward_gradient = nullptr);
  // Hessian of the reward with respect to [obs, action] ((n+m) x (n+m)). The default takes central
  // differences of the reward gradient; models that know their task return its exact Hessian.
  virtual bool reward_hessian(const Observation& obs, const Vector& action, Matrix* hessian);
  // Step size of the finite differences.
  virtual double jacobian_step() const { return 0.001; }
};

}  // namespace grl
