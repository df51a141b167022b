// Basic data types passed between components: observations, actions, transitions.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>

namespace grl {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Terminal codes returned by Environment::step (manual 9.1: 2 = absorbing).
enum Terminal : int { kContinue = 0, kTimeout = 1, kAbsorbing = 2 };

// What an agent sees of the world. `u` is the action that is currently applied (used by
// environments with differential actions); `absorbing` marks an absorbing terminal state.
struct Observation {
  Vector v;
  Vector u;
  bool absorbing = false;

  Eigen::Index size() const { return v.size(); }
  double operator[](Eigen::Index i) const { return v[i]; }
};

enum class ActionType { kUndefined, kExploratory, kGreedy };

struct Action {
  Vector v;
  ActionType type = ActionType::kUndefined;
  double logp = 0.0;

  Eigen::Index size() const { return v.size(); }
  double operator[](Eigen::Index i) const { return v[i]; }
};

// One step of experience. `terminal` marks an absorbing next state: the target is then just the
// reward and `action` is meaningless. Agents keep one Transition and overwrite it every step, so
// building it does not allocate.
struct Transition {
  Vector prev_obs;
  Vector prev_action;
  double tau = 1.0;
  double reward = 0.0;
  Vector obs;
  Vector action;
  bool terminal = false;

  // A value the policy that chose `action` read on its way: Q(obs, action), read with
  // `projector` from `representation` while the representation's version() was `version`
  // (Policy::chosen_read). version 0 means there is none. A predictor that would read
  // Q(obs, action) through the same projector and representation may take `value` instead,
  // as long as the representation's version is still `version`. Agents that do not set it
  // leave it empty.
  struct ValueRead {
    const void* projector = nullptr;
    const void* representation = nullptr;
    uint64_t version = 0;
    double value = 0.0;
  };
  ValueRead next_read;
};

}  // namespace grl
