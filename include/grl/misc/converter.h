// converter/*: remaps state and action vectors between element layouts (e.g. between a robot's
// message format and an agent's observation/action).
#pragma once

#include "grl/core/configurable.h"

namespace grl {

class Converter : public Configurable {
 public:
  // Fills `out` from `in` (allocation-free when out already has the right size).
  virtual void convert_state(const Vector& in, Vector* out) const = 0;
  virtual void convert_action(const Vector& in, Vector* out) const = 0;
};

}  // namespace grl
