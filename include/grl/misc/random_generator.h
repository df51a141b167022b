#pragma once

#include "grl/core/configurable.h"

namespace grl {

// random_generator/*: draws numbers from this object's random stream.
class RandomGenerator : public Configurable {
 public:
  virtual double get() = 0;
};

}  // namespace grl
