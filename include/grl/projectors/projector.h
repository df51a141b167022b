#pragma once

#include <vector>

#include "grl/core/configurable.h"
#include "grl/projectors/projection.h"

namespace grl {

class Projector : public Configurable {
 public:
  // Projects an input (an observation, or an observation-action pair) onto features.
  virtual void project(const Vector& in, Projection* out) const = 0;
  // Projects [in ++ variant] for every variant (e.g. every discrete action) into out[0..n).
  // The default concatenates and calls project(); `out` is resized only when it is too small.
  virtual void project(const Vector& in, const std::vector<Vector>& variants,
                       std::vector<Projection>* out) const;
  // Number of features (the size of the representation's memory).
  virtual size_t memory() const = 0;
  // True when a projection depends on its input alone (nothing it does, such as claiming slots
  // for collision detection, changes later projections) and project(in, variants) gives exactly
  // project(in ++ variant): then a value read through one projection of an input holds for any
  // other. False by default.
  virtual bool pure() const { return false; }
};

}  // namespace grl
