// mapping/puddle: the 48-bit generator against the C library's drand48, the map against an
// independent generation, and the interpolated lookup (environment facts, section 5).
#include "grl/environments/puddle_map.h"

#include <cmath>
#include <cstdlib>

#include "environments/env_test_util.h"

namespace grl::testing {
namespace {

TEST(Lcg48, MatchesTheCLibraryDrand48) {
  for (long seed : {1L, 3L, 4L, 123456789L, -5L}) {
    srand48(seed);
    Lcg48 g(seed);
    for (int i = 0; i < 1000; ++i) ASSERT_EQ(g.uniform(), drand48()) << seed << " " << i;
  }
}

// Independent generation with the C library's generator.
std::vector<double> reference_map(long seed, double sigma, double k) {
  const int N = 65;
  srand48(seed);
  int fsz = static_cast<int>(std::floor(N * 2 * 2.96 * sigma));
  fsz += fsz % 2;
  const int n = N + fsz - 1;
  std::vector<std::vector<double>> noise(n, std::vector<double>(n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u1 = drand48(), u2 = drand48();
      noise[i][j] = std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
    }
  std::vector<double> m(N * N);
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) {
      double sum = 0;
      for (int a = 0; a < fsz; ++a)
        for (int b = 0; b < fsz; ++b) {
          const double x = (a - (fsz - 1) / 2.0) / N, y = (b - (fsz - 1) / 2.0) / N;
          sum += noise[i + a][j + b] * std::exp(-(x * x + y * y) / (2 * sigma * sigma));
        }
      m[i * N + j] = sum / (fsz * fsz);
    }
  auto norm = [&](double lo, double hi) {
    double mn = m[0], mx = m[0];
    for (double v : m) mn = std::min(mn, v), mx = std::max(mx, v);
    for (double& v : m) v = lo + (hi - lo) * (v - mn) / (mx - mn);
  };
  norm(-1, 1);
  for (double& v : m) v = 1 / (1 + std::exp(-k * v));
  norm(0, 1);
  return m;
}

TEST(PuddleMap, EqualsAnIndependentGenerationFromTheSameSeed) {
  auto tree = build("map:\n  type: mapping/puddle\n  seed: 4\n  smoothing: 0.05\n  steepness: 3\n");
  const auto* map = tree->get<PuddleMap>("map");
  const std::vector<double> want = reference_map(4, 0.05, 3);
  for (int i = 0; i < 65; ++i)
    for (int j = 0; j < 65; ++j)
      ASSERT_NEAR(map->cell(i, j), want[i * 65 + j], 1e-12) << i << "," << j;
}

TEST(PuddleMap, RangeSeedsAndInterpolation) {
  auto tree = build(
      "a:\n  type: mapping/puddle\n  seed: 3\n  smoothing: 0.08\n  steepness: 2\n"
      "b:\n  type: mapping/puddle\n  seed: 3\n  smoothing: 0.08\n  steepness: 2\n"
      "c:\n  type: mapping/puddle\n  seed: 5\n  smoothing: 0.08\n  steepness: 2\n");
  auto* a = tree->get<PuddleMap>("a");
  const auto* b = tree->get<PuddleMap>("b");
  const auto* c = tree->get<PuddleMap>("c");
  double mn = 1, mx = 0, diff = 0;
  for (int i = 0; i < 65; ++i)
    for (int j = 0; j < 65; ++j) {
      mn = std::min(mn, a->cell(i, j));
      mx = std::max(mx, a->cell(i, j));
      ASSERT_EQ(a->cell(i, j), b->cell(i, j));
      diff = std::max(diff, std::fabs(a->cell(i, j) - c->cell(i, j)));
    }
  EXPECT_DOUBLE_EQ(mn, 0);
  EXPECT_DOUBLE_EQ(mx, 1);
  EXPECT_GT(diff, 0.1);
  // Grid points, bilinear interpolation (rows are y, columns x), clamping outside the square.
  EXPECT_DOUBLE_EQ(a->height(10 / 64.0, 20 / 64.0), a->cell(20, 10));
  const double mid = a->height(10.5 / 64, 20.25 / 64);
  const double want = 0.75 * 0.5 * (a->cell(20, 10) + a->cell(20, 11)) +
                      0.25 * 0.5 * (a->cell(21, 10) + a->cell(21, 11));
  EXPECT_NEAR(mid, want, 1e-12);
  EXPECT_DOUBLE_EQ(a->height(1, 1), a->cell(64, 64));
  EXPECT_DOUBLE_EQ(a->height(-0.5, 0), a->cell(0, 0));
  EXPECT_DOUBLE_EQ(a->height(2, 0), a->cell(0, 64));
  Vector out;
  EXPECT_DOUBLE_EQ(a->read(constant({0.3, 0.6}), &out), a->height(0.3, 0.6));
  EXPECT_EQ(out.size(), 1);
}

TEST(PuddleMap, SteepnessIsRangeChecked) {
  EXPECT_NE(build_error("map:\n  type: mapping/puddle\n  steepness: 60\n"), "");
}

}  // namespace
}  // namespace grl::testing
