// Black-box policy optimisers (manual appendix N): optimizer/cma (CMA-ES) and optimizer/rwa
// (reward-weighted averaging), used by agent/black_box. An optimiser proposes a population of
// parameter vectors for a parameterized policy prototype; the agent evaluates them one by one
// and reports each one's return (higher is better).
#pragma once

#include "grl/core/configurable.h"

namespace grl {

class ParameterizedPolicy;

class Optimizer : public Configurable {
 public:
  // Number of candidates per generation.
  virtual size_t size() const = 0;
  // The parameters of candidate `i` (0 <= i < size()) of the current generation.
  virtual const Vector& candidate(size_t i) const = 0;
  // The return of candidate `i`. Once every candidate of a generation has been reported the
  // optimiser moves on to the next generation.
  virtual void report(size_t i, double reward) = 0;
  // The parameters of the best single candidate seen so far (the initial parameters before any
  // report). The prototype policy holds these whenever no candidate is being evaluated.
  virtual const Vector& best() const = 0;
  // The policy prototype whose parameters are optimised.
  virtual ParameterizedPolicy& policy() = 0;
};

}  // namespace grl
