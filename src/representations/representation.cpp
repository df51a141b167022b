#include "grl/representations/representation.h"

#include "grl/traces/trace.h"

namespace grl {

void Representation::update(const Trace& trace, double delta) {
  for (size_t i = 0; i < trace.size(); ++i) {
    const TraceEntry& e = trace.entry(i);
    update(e.projection, delta * e.weight);
  }
}

void Representation::update(const Trace& trace, const Vector& delta) {
  thread_local Vector scaled;
  for (size_t i = 0; i < trace.size(); ++i) {
    const TraceEntry& e = trace.entry(i);
    scaled = delta * e.weight;
    update(e.projection, scaled);
  }
}

double Representation::update_toward(const Projection& p, double target, double alpha) {
  const double delta = target - value(p);
  update(p, alpha * delta);
  return delta;
}

void Representation::write(const Projection& p, const Vector& target, double alpha) {
  thread_local Vector current, delta;
  read(p, &current);
  delta = alpha * (target - current);
  update(p, delta);
}

}  // namespace grl
