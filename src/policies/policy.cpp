#include "grl/policies/policy.h"

namespace grl {

double Policy::read(const Vector& input, Vector* result) {
  Observation obs;
  obs.v = input;
  Action action;
  act(1.0, obs, &action);
  *result = action.v;
  return result->size() ? (*result)[0] : 0.0;
}

double ValuePolicy::value(const Observation& in) {
  thread_local Vector v, p;
  values(in, &v);
  distribution(in, &p);
  return v.dot(p);
}

}  // namespace grl
