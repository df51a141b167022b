// text::put_fixed / put_int write output columns through std::to_chars: they must give exactly
// the characters of the stream formatting they replace (setw + fixed + setprecision).
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>

#include "grl/core/text.h"

namespace grl {
namespace {

std::string by_stream(double v, int decimals, int width) {
  std::ostringstream os;
  os << std::setw(width) << std::fixed << std::setprecision(decimals) << v;
  return os.str();
}

std::string by_columns(double v, int decimals, int width) {
  std::ostringstream os;
  text::put_fixed(os, v, decimals, width);
  return os.str();
}

TEST(TextColumns, FixedMatchesStreamFormatting) {
  const double inf = std::numeric_limits<double>::infinity();
  // Ties in the binary value (0.0625 -> 0.062 and 0.1875 -> 0.188 round to even), carries,
  // signed zeros, values wider than the column, and the non-finite values.
  const double values[] = {0,       -0.0,     0.0625,  0.1875,   -0.0625, 2.5e-4,   -2.5e-4,
                           0.9995,  -0.9995,  999.9995, 1e15,    -1e15,   1.5e300,  -1903.25,
                           123.4565, 5e-324,  -5e-324,  inf,     -inf,    std::nan(""), -std::nan(""),
                           1.0625,  1.1875,   2.5,      3.5,     -0.5,    -2.5,     999999999999999.9,
                           1e15,    -1e15 + 0.125, 0.0005, 9.0071992547409915e15};
  for (double v : values) {
    for (int decimals : {0, 1, 2, 3, 4, 6}) {
      for (int width : {0, 15}) {
        EXPECT_EQ(by_columns(v, decimals, width), by_stream(v, decimals, width))
            << "value " << std::hexfloat << v << ", " << decimals << " decimals, width " << width;
      }
    }
  }
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> mantissa(-1, 1);
  std::uniform_int_distribution<int> exponent(-12, 12);
  // Random values of every magnitude, and values on the rounding ties of 1 to 3 decimals
  // (odd multiples of 2^-k near multiples of 10^-d are exact binary ties only for d <= k).
  for (int i = 0; i < 20000; ++i) {
    const double v = std::ldexp(mantissa(gen), 3 * exponent(gen));
    for (int decimals = 0; decimals <= 4; ++decimals)
      ASSERT_EQ(by_columns(v, decimals, 15), by_stream(v, decimals, 15)) << std::hexfloat << v;
    const double tie = std::ldexp(std::round(std::ldexp(v, 6)) + 0.5, -6);
    for (int decimals = 0; decimals <= 3; ++decimals)
      ASSERT_EQ(by_columns(tie, decimals, 0), by_stream(tie, decimals, 0)) << std::hexfloat << tie;
  }
}

TEST(TextColumns, IntegersArePaddedLikeSetw) {
  for (int64_t v : {int64_t(0), int64_t(7), int64_t(-42), int64_t(123456789012345), INT64_MIN, INT64_MAX}) {
    for (int width : {0, 5, 15, 40}) {
      std::ostringstream expected, actual;
      expected << std::setw(width) << v;
      text::put_int(actual, v, width);
      EXPECT_EQ(actual.str(), expected.str()) << v << " width " << width;
    }
  }
}

TEST(TextColumns, StreamFlagsAreLeftAlone) {
  std::ostringstream os;
  os << std::scientific << std::setprecision(2);
  text::put_fixed(os, 1.5, 3, 8);
  os << ' ' << 1.5;
  EXPECT_EQ(os.str(), "   1.500 1.50e+00");
}

}  // namespace
}  // namespace grl
