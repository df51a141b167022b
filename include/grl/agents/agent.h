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
  // Appends the names of the columns report() writes, in order (for the output's header line).
  virtual void report_columns(std::vector<std::string>* names) const {}
};

// agent/sub/*: an agent that states how confident it is to act at an observation; master agents
// (agent/master/*) choose among sub-agents by it.
class SubAgent : public Agent {
 public:
  // Usually in [0, 1]: 1 = this agent should act at `obs`.
  virtual double confidence(const Observation& obs) = 0;
};

}  // namespace grl
