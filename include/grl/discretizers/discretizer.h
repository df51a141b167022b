// Discretizers give a list of discrete points spanning a continuous space (usually the actions).
#pragma once

#include <vector>

#include "grl/core/configurable.h"

namespace grl {

class Discretizer : public Configurable {
 public:
  // The points available at `point` (most discretizers ignore it). The reference stays valid
  // until the next call.
  virtual const std::vector<Vector>& options(const Vector& point) = 0;
  // Number of points (state-independent discretizers).
  virtual size_t size() const = 0;
  // The index of the point nearest to v.
  virtual size_t discretize(const Vector& v) const = 0;
};

}  // namespace grl
