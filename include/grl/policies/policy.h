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
  // The value of the action the last act() chose, if the policy read one that a predictor can
  // reuse (see Transition::ValueRead); empty by default.
  virtual void chosen_read(Transition::ValueRead* out) const { *out = {}; }
};

// A policy with an explicit parameter vector (PID or state-feedback gains, an actor's weights):
// policy search and solvers read and set it.
class ParameterizedPolicy : public Policy {
 public:
  virtual size_t size() const = 0;
  virtual Vector params() const = 0;
  // `params` must have size() elements (ConfigError otherwise).
  virtual void set_params(const Vector& params) = 0;
};

// mapping/policy/parameterized/state_feedback: u = clip(u0 + L (x0 - x)). Solvers (LQR) set the
// operating point and the gains; params() are the gains in the manual's layout
// [in1_out1, ..., in1_outN, ..., inN_out1, ..., inN_outN].
class StateFeedbackPolicy : public ParameterizedPolicy {
 public:
  // `gains` is outputs x inputs (L above).
  virtual void set_operating_point(const Vector& state, const Vector& action, const Matrix& gains) = 0;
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
