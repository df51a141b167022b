// grl::sine (include/grl/core/math.h) against long double sinl: accuracy in ulps over the
// ranges the dynamics use, exact values, symmetry and the inputs it hands to std::sin.
#include "grl/core/math.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "grl/core/rng.h"

namespace grl {
namespace {

// |value - exact| in units of the last place of the exact value rounded to double.
double ulps(double value, long double exact) {
  const double rounded = static_cast<double>(exact);
  const double ulp = std::nextafter(std::fabs(rounded), std::numeric_limits<double>::infinity()) - std::fabs(rounded);
  return static_cast<double>(std::fabs(static_cast<long double>(value) - exact) / ulp);
}

double worst_ulps(double range, int samples, uint64_t seed) {
  Rng rng(seed);
  double worst = 0;
  for (int i = 0; i < samples; ++i) {
    const double x = rng.uniform(-range, range);
    worst = std::max(worst, ulps(sine(x), sinl(static_cast<long double>(x))));
  }
  return worst;
}

TEST(Sine, IsWithinOneAndAHalfUlpsOfTheExactValue) {
  // The library's sin is within about 0.52 ulp; the Taylor kernels and the reduction add a
  // little more, measured at 1.06 ulp on [-4, 4] and 1.34 ulp up to 1e5.
  EXPECT_LE(worst_ulps(0.8, 200000, 1), 1.5);
  EXPECT_LE(worst_ulps(4, 200000, 2), 1.5);
  EXPECT_LE(worst_ulps(50, 200000, 3), 1.5);
  EXPECT_LE(worst_ulps(99999, 200000, 4), 1.5);
  // Tiny arguments, where sin x rounds to x or nearly.
  EXPECT_LE(worst_ulps(1e-7, 10000, 5), 1.0);
}

TEST(Sine, IsAccurateNearEveryMultipleOfHalfPi) {
  // Where the reduction cancels most bits: k pi/2 rounded to double, and its neighbours.
  for (int k = -2000; k <= 2000; ++k) {
    const double x0 = k * (M_PI / 2);
    for (double x : {std::nextafter(x0, -1e9), x0, std::nextafter(x0, 1e9)}) {
      const long double exact = sinl(static_cast<long double>(x));
      if (std::fabs(exact) < 1e-300L) continue;
      ASSERT_LE(ulps(sine(x), exact), 1.5) << "x = " << x << " (k = " << k << ")";
    }
  }
}

TEST(Sine, HasTheExactValuesAndSymmetries) {
  EXPECT_EQ(sine(0.0), 0.0);
  EXPECT_FALSE(std::signbit(sine(0.0)));
  EXPECT_TRUE(std::signbit(sine(-0.0)));
  EXPECT_EQ(sine(1e-10), 1e-10);
  EXPECT_EQ(sine(M_PI / 2), 1.0);
  EXPECT_EQ(sine(-M_PI / 2), -1.0);
  // sin(pi/6) = 1/2; M_PI/6 is below pi/6 by about 1.7e-17, so the result is 0.5 or the double
  // just below it.
  EXPECT_NEAR(sine(M_PI / 6), 0.5, 0x1p-53);
  // The double nearest to pi is pi - 1.2246467991473532e-16, and sin of it is that difference.
  EXPECT_NEAR(sine(M_PI), 1.2246467991473532e-16, 1e-31);
  Rng rng(6);
  for (int i = 0; i < 10000; ++i) {
    const double x = rng.uniform(-100, 100);
    ASSERT_EQ(sine(-x), -sine(x)) << x;
    ASSERT_LE(std::fabs(sine(x)), 1.0) << x;
  }
}

TEST(Sine, HandsLargeAndNonFiniteArgumentsToTheLibrary) {
  EXPECT_EQ(sine(1e6), std::sin(1e6));
  EXPECT_EQ(sine(-3e300), std::sin(-3e300));
  EXPECT_TRUE(std::isnan(sine(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(std::isnan(sine(std::numeric_limits<double>::infinity())));
  EXPECT_TRUE(std::isnan(sine(-std::numeric_limits<double>::infinity())));
}

}  // namespace
}  // namespace grl
