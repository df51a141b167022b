// Classic RK4 with k_i = h f(.), in the environment facts' order of operations (so that the time
// component of the state accumulates exactly as in the reference). model/dynamical integrates
// run-time sized states through Dynamics::eval; dynamics that know their state size can give the
// same steps with the derivative inlined and the state in registers (Rk4Integrable).
#pragma once

#include "grl/core/types.h"

namespace grl {

// Implemented by dynamics (next to Dynamics) that integrate themselves: model/dynamical then calls
// integrate() instead of its own loop over Dynamics::eval.
class Rk4Integrable {
 public:
  virtual ~Rk4Integrable() = default;
  // Advances the n-element state x by `steps` RK4 steps of size h at a constant actuation, with
  // exactly the arithmetic of rk4_steps (so results equal the model's own loop). Returns false,
  // leaving x alone, when it cannot (e.g. a state of another size).
  virtual bool integrate(double h, int steps, double* x, Eigen::Index n, const Vector& actuation) const = 0;
};

// Advances x[0..N) by `steps` RK4 steps of size h; eval(const double* x, double* xd) writes the
// derivative. The results are those of model/dynamical's loop, bit for bit. The one difference
// in the operations: the midpoints x + (k h) / 2 are formed as x + k (h / 2), so that the chain
// from one derivative to the next has one multiplication instead of a multiplication and a
// halving. Halving is exact and rounding commutes with it, so both give the same double unless
// k h / 2 is subnormal (below 2.2e-308).
template <int N, class Eval>
inline void rk4_steps(double h, int steps, double* x, Eval eval) {
  const double half = h / 2;
  double k1[N], k2[N], k3[N], k4[N], t[N];
  for (int s = 0; s < steps; ++s) {
    eval(x, k1);
    for (int i = 0; i < N; ++i) {
      t[i] = x[i] + k1[i] * half;
      k1[i] *= h;
    }
    eval(t, k2);
    for (int i = 0; i < N; ++i) {
      t[i] = x[i] + k2[i] * half;
      k2[i] *= h;
    }
    eval(t, k3);
    for (int i = 0; i < N; ++i) {
      k3[i] *= h;
      t[i] = x[i] + k3[i];
    }
    eval(t, k4);
    for (int i = 0; i < N; ++i) {
      k4[i] *= h;
      x[i] += (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]) / 6;
    }
  }
}

}  // namespace grl
