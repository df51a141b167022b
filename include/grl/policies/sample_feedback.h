// mapping/policy/sample_feedback: a time-indexed state feedback controller over the samples of a
// trajectory (set by solver/ilqg): at time t it uses the last sample k with t_k <= t,
//   u = clip(u_k + L_k (x - x_k), output_min, output_max).
#pragma once

#include <vector>

#include "grl/policies/policy.h"

namespace grl {

class SampleFeedbackPolicy : public Policy {
 public:
  // times[k], states[k], actions[k] and gains[k] (m x n) of every sample, times increasing.
  virtual void set_samples(const std::vector<double>& times, const std::vector<Vector>& states,
                           const std::vector<Vector>& actions, const std::vector<Matrix>& gains) = 0;
};

}  // namespace grl
