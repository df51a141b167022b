// How learned transition models store a transition (shared by predictor/model and the learned
// observation models). Internal to src/.
//
// Input: [observation, action]. Outputs (the representation's |S|+2 or |S|+3 outputs):
//   0..n-1  the next observation, or for `differential` dimensions its change s'_i - s_i (for
//           dimensions with a `wrapping` period w_i > 0 the change is wrapped into [-w_i/2, w_i/2));
//   n       the reward;
//   n+1     1 if the next state is absorbing, else 0;
//   n+2     (only with |S|+3 outputs) the step time tau, for models without a fixed control step.
// Decoding adds the change back and wraps dimensions with a period into [min_i, min_i + w_i)
// (min_i from observation_min when known, else 0).
#pragma once

#include <cmath>
#include <string>

#include "grl/core/configuration.h"
#include "grl/core/text.h"

namespace grl::transition_encoding {

// A flag or period per dimension: empty = zeros, one element = replicated.
inline Vector per_dimension(const Vector& v, Eigen::Index n, const std::string& name, const std::string& path) {
  if (v.size() == 0) return Vector::Zero(n);
  if (v.size() == 1 && n > 1) return Vector::Constant(n, v[0]);
  if (v.size() != n) {
    throw ConfigError("'" + name + "' should have one entry per observation dimension (" + std::to_string(n) +
                          "), found " + text::format_vector(v),
                      path);
  }
  return v;
}

inline double wrap_difference(double d, double w) {
  if (!(w > 0)) return d;
  d = std::fmod(d + w / 2, w);
  if (d < 0) d += w;
  return d - w / 2;
}

inline double wrap_into(double x, double base, double w) {
  if (!(w > 0)) return x;
  double r = std::fmod(x - base, w);
  if (r < 0) r += w;
  if (r >= w) r -= w;
  return base + r;
}

// Target outputs for a transition obs --action--> next with reward and absorbing flag.
inline void encode(const Vector& obs, const Vector& next, double reward, bool absorbing, double tau,
                   const Vector& differential, const Vector& wrapping, Eigen::Index outputs, Vector* out) {
  const Eigen::Index n = obs.size();
  if (out->size() != outputs) out->resize(outputs);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (differential[i] != 0) {
      (*out)[i] = wrap_difference(next[i] - obs[i], wrapping[i]);
    } else {
      (*out)[i] = next[i];
    }
  }
  (*out)[n] = reward;
  (*out)[n + 1] = absorbing ? 1.0 : 0.0;
  if (outputs > n + 2) (*out)[n + 2] = tau;
}

// The next observation from stored outputs.
inline void decode(const Vector& obs, const Vector& out, const Vector& differential, const Vector& wrapping,
                   const Vector& base, Vector* next) {
  const Eigen::Index n = obs.size();
  if (next->size() != n) next->resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    double x = differential[i] != 0 ? obs[i] + out[i] : out[i];
    (*next)[i] = wrap_into(x, base.size() ? base[i] : 0.0, wrapping[i]);
  }
}

}  // namespace grl::transition_encoding
