// Representations: supervised function approximators read and updated through projections.
//
// update(p, delta) moves the prediction at p by delta (for binary features every indexed
// parameter gets delta and the read is their mean; for weighted or dense features the update is
// normalised by the squared norm), so write(p, target, alpha) moves it by alpha*(target - value).
#pragma once

#include "grl/core/configurable.h"
#include "grl/projectors/projection.h"

namespace grl {

class Trace;

class Representation : public Configurable {
 public:
  virtual size_t outputs() const = 0;
  // All outputs at p (result is resized to outputs()).
  virtual void read(const Projection& p, Vector* result) const = 0;
  // Output 0 at p, without allocating.
  virtual double value(const Projection& p) const = 0;
  // out[k] = value(ps[k]) for k < n (a policy reading every action's value): representations
  // may read them in one pass; the values are the same.
  virtual void values(const Projection* ps, size_t n, double* out) const {
    for (size_t k = 0; k < n; ++k) out[k] = value(ps[k]);
  }
  // Moves the prediction at p by delta (one entry per output).
  virtual void update(const Projection& p, const Vector& delta) = 0;
  // Moves output 0 at p by delta.
  virtual void update(const Projection& p, double delta) = 0;
  // For every trace entry: update(entry, delta * weight).
  virtual void update(const Trace& trace, double delta);
  virtual void update(const Trace& trace, const Vector& delta);
  // Supervised write: moves the prediction alpha of the way to target.
  virtual void write(const Projection& p, const Vector& target, double alpha = 1.0);
  // The temporal-difference step on output 0: returns delta = target - value(p) and moves the
  // prediction at p by alpha * delta, i.e. update(p, alpha * delta). Representations may do
  // both in one pass over the parameters; the result is the same.
  virtual double update_toward(const Projection& p, double target, double alpha);
  // End of a batch of writes (batch learners train here).
  virtual void finalize() {}
  // A number that changes whenever any prediction may have changed (every update, write,
  // reset, load or set_params), so that a value read at one version holds while the version
  // does. 0 means the representation does not keep one (the default).
  virtual uint64_t version() const { return 0; }
};

// A representation with an explicit parameter vector (linear, ANN): policy search and save/load
// work on it.
class ParameterizedRepresentation : public Representation {
 public:
  virtual size_t size() const = 0;
  virtual Vector params() const = 0;
  virtual void set_params(const Vector& params) = 0;
};

}  // namespace grl
