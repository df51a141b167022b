// Model-based predictors that back up a value function through an observation model at chosen
// states (predictor/full/qi, predictor/full/vi); solver/vi sweeps them over a state grid.
#pragma once

#include "grl/predictors/predictor.h"

namespace grl {

class FullPredictor : public LoggedPredictor {
 public:
  // A full backup at `obs` through the model; returns the largest absolute change of a value.
  virtual double backup(const Vector& obs) = 0;
};

}  // namespace grl
