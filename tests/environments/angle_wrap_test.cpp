// The angle helpers shared by the tasks: fmod_2pi gives exactly std::fmod(a, 2pi), bit for bit
// (also the sign of zero results), on both sides of every boundary of its fast paths.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "grl/environments/regulator.h"

namespace grl {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(a)) == 0; }

TEST(AngleWrap, Fmod2PiEqualsLibraryFmodBitForBit) {
  const double two_pi = 2 * M_PI, inf = std::numeric_limits<double>::infinity();
  std::vector<double> values = {0, -0.0, 1, -1, M_PI, -M_PI, 1e300, -1e300, 5e-324, inf, -inf};
  for (double b : {two_pi, 2 * two_pi, 3 * two_pi, 0.5 * two_pi}) {
    for (double s : {1.0, -1.0}) {
      double x = s * b;
      values.push_back(x);
      values.push_back(std::nextafter(x, inf));
      values.push_back(std::nextafter(x, -inf));
    }
  }
  std::mt19937_64 gen(3);
  std::uniform_real_distribution<double> wide(-40, 40);
  for (int i = 0; i < 100000; ++i) values.push_back(wide(gen));
  for (double v : values) {
    const double expected = std::fmod(v, two_pi), actual = fmod_2pi(v);
    EXPECT_TRUE(same_bits(actual, expected) || (std::isnan(actual) && std::isnan(expected)))
        << std::hexfloat << v << ": " << actual << " instead of " << expected;
  }
}

TEST(AngleWrap, WrapsIntoTheirRanges) {
  EXPECT_EQ(wrap_positive(-0.5), 2 * M_PI - 0.5);
  EXPECT_EQ(wrap_positive(2 * M_PI + 0.25), 0.25 + 2 * M_PI - 2 * M_PI);
  EXPECT_DOUBLE_EQ(wrap_centered(M_PI + 0.5), -M_PI + 0.5);
  EXPECT_DOUBLE_EQ(upright_distance(-(2 * M_PI - 0.5)), -0.5);
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> wide(-100, 100);
  for (int i = 0; i < 10000; ++i) {
    const double a = wide(gen);
    const double p = wrap_positive(a), c = wrap_centered(a), u = upright_distance(a);
    EXPECT_GE(p, 0);
    EXPECT_LT(p, 2 * M_PI);
    EXPECT_GE(c, -M_PI - 1e-12);
    EXPECT_LT(c, M_PI + 1e-12);
    EXPECT_LE(std::fabs(u), M_PI);
    EXPECT_NEAR(std::cos(p), std::cos(a), 1e-9);
  }
}

}  // namespace
}  // namespace grl
