// Elementary functions for the hot paths of the dynamics, written out here so that they are
// fast in the dependency chain of an integrator and give the same bits on every machine (they
// depend only on IEEE double arithmetic, not on the C library's version).
#pragma once

#include <cmath>
#include <cstdint>

namespace grl {
namespace detail {

// pi/2 as the sum of three doubles: the first two have 33 significant bits, so n * part is
// exact for |n| < 2^20; the third is the rest rounded. 2/pi rounded.
constexpr double kHalfPi1 = 0x1.921fb54400000p+0, kHalfPi2 = 0x1.0b4611a600000p-34,
                 kHalfPi3 = 0x1.3198a2e037073p-69, kTwoOverPi = 0x1.45f306dc9c883p-1;

// Taylor series of sin and cos on |r| <= pi/4 up to r^17 and r^16 (the first omitted terms are
// below 1e-19 there), evaluated in Estrin's scheme: pairs of terms in parallel, so the
// polynomial adds about a third of the latency of Horner's rule.
inline double sin_kernel(double r) {
  const double z = r * r, z2 = z * z, z4 = z2 * z2;
  const double a = -1.0 / 6 + z * (1.0 / 120), b = -1.0 / 5040 + z * (1.0 / 362880);
  const double c = -1.0 / 39916800 + z * (1.0 / 6227020800);
  const double d = -1.0 / 1307674368000 + z * (1.0 / 355687428096000);
  const double p = (a + z2 * b) + z4 * (c + z2 * d);
  return r + (r * z) * p;
}

inline double cos_kernel(double r) {
  const double z = r * r, z2 = z * z, z4 = z2 * z2;
  const double a = 1.0 / 24 + z * (-1.0 / 720), b = 1.0 / 40320 + z * (-1.0 / 3628800);
  const double c = 1.0 / 479001600 + z * (-1.0 / 87178291200);
  const double d = 1.0 / 20922789888000 + z * (-1.0 / 6402373705728000);
  const double p = (a + z2 * b) + z4 * (c + z2 * d);
  // 1 - z/2 rounded, plus what the rounding lost, so that the sum keeps the small terms' bits.
  const double hz = 0.5 * z, w = 1.0 - hz;
  return w + (((1.0 - w) - hz) + z2 * p);
}

}  // namespace detail

// sin(x), within 1.4 ulp of the exact value for |x| < 1e5 (tests/core/math_test.cpp measures
// it against long double sinl); std::sin beyond, and for infinities and NaN. Odd: sine(-x) is
// exactly -sine(x).
inline double sine(double x) {
  const double ax = std::fabs(x);
  if (ax < 0x1p-26) return x;  // sin x rounds to x (this keeps the sign of zero)
  if (!(ax < 1e5)) return std::sin(x);
  // Nearest integer to x 2/pi: adding and removing 1.5 * 2^52 rounds the fraction away.
  const double n = (x * detail::kTwoOverPi + 0x1.8p52) - 0x1.8p52;
  // r + e = x - n pi/2. The first product and difference are exact; the rounding errors of the
  // other two go into e.
  const double t = x - n * detail::kHalfPi1, u = n * detail::kHalfPi2, v0 = t - u;
  const double w = n * detail::kHalfPi3, r = v0 - w;
  const double e = ((t - v0) - u) + ((v0 - r) - w);
  const int64_t q = static_cast<int64_t>(n) & 3;
  // To first order in e: sin(r + e) = sin r + e cos r and cos(r + e) = cos r - e sin r.
  const double v = (q & 1) ? detail::cos_kernel(r) - e * r : detail::sin_kernel(r) + e;
  return (q & 2) ? -v : v;
}

}  // namespace grl
