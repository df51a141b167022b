// Mappings map vectors to vectors; policies map observations to actions.
#pragma once

#include "grl/core/configurable.h"

namespace grl {

class Mapping : public Configurable {
 public:
  // Output for `input`; returns result[0].
  virtual double read(const Vector& input, Vector* result) = 0;
};

class Policy : public Mapping {
 public:
  // `time` is the time within the episode: 0 marks an episode start.
  virtual void act(double time, const Observation& in, Action* out) = 0;
  double read(const Vector& input, Vector* result) override;
};

class Discretizer;

// A policy that chooses among discrete actions by their values (mapping/policy/value/*).
class ValuePolicy : public Policy {
 public:
  // Values of every discrete action at `in` (or of the successor states, for V policies).
  virtual void values(const Observation& in, Vector* out) = 0;
  // Probability of each discrete action at `in`.
  virtual void distribution(const Observation& in, Vector* out) = 0;
  // The discrete actions.
  virtual const std::vector<Vector>& actions(const Observation& in) = 0;
  // Expected value of the policy at `in`.
  virtual double value(const Observation& in);
};

}  // namespace grl
