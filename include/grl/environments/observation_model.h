// Observation models predict the outcome of an action from an observation (for planning and
// model-based policies): mapping/policy/value/v, mapping/displacement, agent/dyna, solvers.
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
};

}  // namespace grl
