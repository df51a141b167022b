// Pieces shared by the temporal-difference predictors (algorithm facts B.3-B.5). Internal to
// src/predictors.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "grl/core/configuration.h"
#include "grl/representations/representation.h"
#include "grl/traces/trace.h"

namespace grl::td {

// base^tau without calling pow for the usual tau = 1.
inline double power(double base, double tau) { return tau == 1 ? base : std::pow(base, tau); }

// The trace part of an eligibility-trace step: every entry already in the trace moves by
// step * decay * weight(entry), then p joins the trace with `decay`.
inline void trace_tail(Representation& representation, Trace* trace, const Projection& p, double step,
                       double decay) {
  if (trace == nullptr) return;
  if (trace->size() > 0 && step != 0 && decay != 0) representation.update(*trace, step * decay);
  trace->add(p, decay);
}

// One eligibility-trace step (facts B.3): the prediction at p moves by `step` (= alpha delta),
// every entry already in the trace by step * decay * weight(entry), and p then joins the trace
// with `decay` (= (gamma lambda)^tau). Without a trace only the direct update happens.
inline void trace_step(Representation& representation, Trace* trace, const Projection& p,
                       double step, double decay) {
  representation.update(p, step);
  trace_tail(representation, trace, p, step, decay);
}

// The usual TD step: delta = target - value(p), then trace_step with step alpha * delta. The
// representation reads and moves p's parameters in one pass (Representation::update_toward).
// Returns delta.
inline double td_step(Representation& representation, Trace* trace, const Projection& p, double target,
                      double alpha, double decay) {
  const double delta = representation.update_toward(p, target, alpha);
  trace_tail(representation, trace, p, alpha * delta, decay);
  return delta;
}

// Same for a vector-valued step (actor representations with several outputs).
inline void trace_step(Representation& representation, Trace* trace, const Projection& p,
                       const Vector& step, double decay, Vector* scratch) {
  representation.update(p, step);
  if (trace == nullptr) return;
  if (trace->size() > 0 && decay != 0) {
    *scratch = step * decay;
    representation.update(*trace, *scratch);
  }
  trace->add(p, decay);
}

// A trace is needed whenever lambda > 0 (otherwise lambda would silently be ignored).
inline void require_trace(const Trace* trace, double lambda, const std::string& name,
                          const std::string& path) {
  if (trace == nullptr && lambda > 0) {
    throw ConfigError("lambda is " + std::to_string(lambda) + " but no " + name +
                          " is given; add a " + name + " or set lambda to 0",
                      path);
  }
}

// Per-dimension step limit: empty = none, one element = the same for every dimension.
inline void clip_step(const Vector& limit, Vector* step) {
  if (limit.size() == 0) return;
  for (Eigen::Index i = 0; i < step->size(); ++i) {
    const double l = limit.size() == 1 ? limit[0] : limit[i];
    (*step)[i] = std::clamp((*step)[i], -l, l);
  }
}

}  // namespace grl::td
