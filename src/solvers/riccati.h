// The discrete algebraic Riccati equation (internal to src/solvers).
//
//   X = A^T X A - A^T X B (R + B^T X B)^-1 B^T X A + Q
//
// solved by the structure-preserving doubling algorithm (Chu, Fan, Lin, Wang 2004): with
// A_0 = A, G_0 = B R^-1 B^T, H_0 = Q,
//   W = I + G_k H_k,  A_{k+1} = A_k W^-1 A_k,  G_{k+1} = G_k + A_k W^-1 G_k A_k^T,
//   H_{k+1} = H_k + A_k^T H_k W^-1 A_k,
// H_k converges quadratically to the stabilising solution X (for a stabilisable (A, B), a
// detectable (Q^1/2, A) and R > 0).
#pragma once

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "grl/core/types.h"

namespace grl::riccati {

// Returns false if R is not positive definite or the iteration does not converge.
inline bool solve_dare(const Matrix& A, const Matrix& B, const Matrix& Q, const Matrix& R, Matrix* X,
                       int max_iterations = 200, double tolerance = 1e-12) {
  const Eigen::Index n = A.rows();
  Eigen::LLT<Matrix> r(R);
  if (r.info() != Eigen::Success) return false;
  Matrix a = A, g = B * r.solve(B.transpose()), h = Q;
  g = 0.5 * (g + g.transpose()).eval();
  h = 0.5 * (h + h.transpose()).eval();
  const Matrix I = Matrix::Identity(n, n);
  for (int it = 0; it < max_iterations; ++it) {
    Eigen::PartialPivLU<Matrix> w(I + g * h);
    const Matrix wa = w.solve(a), wg = w.solve(g);
    const Matrix h_next = h + a.transpose() * h * wa;
    g = g + a * wg * a.transpose();
    a = a * wa;
    g = 0.5 * (g + g.transpose()).eval();
    const double change = (h_next - h).norm();
    h = 0.5 * (h_next + h_next.transpose());
    if (!h.allFinite()) return false;
    if (change <= tolerance * std::max(1.0, h.norm())) {
      *X = h;
      return true;
    }
  }
  return false;
}

// The LQR gain L = (R + B^T X B)^-1 B^T X A (u = -L x).
inline Matrix gain(const Matrix& A, const Matrix& B, const Matrix& R, const Matrix& X) {
  return (R + B.transpose() * X * B).ldlt().solve(B.transpose() * X * A);
}

}  // namespace grl::riccati
