// Samplers choose an index from a vector of (unnormalised) values, e.g. an action from Q-values.
#pragma once

#include "grl/core/configurable.h"

namespace grl {

class Sampler : public Configurable {
 public:
  // `time` is the time within the episode (0 at its start: decaying samplers decay then).
  virtual size_t sample(double time, const Vector& values, ActionType* type) = 0;
  // The probability of each index.
  virtual void distribution(const Vector& values, Vector* dist) const = 0;
};

}  // namespace grl

namespace grl {
// The index of the largest value; with `random_ties`, uniformly among all exact maxima.
size_t greedy_index(const Vector& values, bool random_ties, Rng& rng);
}  // namespace grl
