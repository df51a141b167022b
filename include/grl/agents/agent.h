// Agents: receive observations episode by episode and return actions (RL-Glue style).
#pragma once

#include <ostream>

#include "grl/core/configurable.h"

namespace grl {

class Agent : public Configurable {
 public:
  // First observation of an episode.
  virtual void start(const Observation& obs, Action* action) = 0;
  // A step of `tau` that gave `reward` and ended in `obs` (which may be a timeout state).
  virtual void step(double tau, const Observation& obs, double reward, Action* action) = 0;
  // The episode ended in an absorbing state.
  virtual void end(double tau, const Observation& obs, double reward) = 0;
  // Appends extra columns to the experiment's output line.
  virtual void report(std::ostream& os) const {}
};

}  // namespace grl
