// mapping/multisine: bounded, smooth, reproducible from the seed, redrawn per run.
#include <gtest/gtest.h>

#include <cmath>

#include "grl/policies/policy.h"
#include "support/test_util.h"

namespace grl {
namespace {

const char* kYaml = R"(
mapping:
  type: mapping/multisine
  inputs: 2
  outputs: 3
  sines: 4
)";

TEST(Multisine, OutputsAreBoundedByTheSumOfAmplitudes) {
  auto tree = testing::build(kYaml, 1);
  auto* m = tree->get<Mapping>("mapping");
  Vector x(2), y;
  Rng rng(99);
  double largest = 0;
  for (int k = 0; k < 2000; ++k) {
    x << rng.uniform(-5, 5), rng.uniform(-5, 5);
    const double first = m->read(x, &y);
    ASSERT_EQ(y.size(), 3);
    EXPECT_EQ(first, y[0]);
    largest = std::max(largest, y.cwiseAbs().maxCoeff());
  }
  EXPECT_LE(largest, 1.0);  // amplitudes are U(0,1)/sines
  EXPECT_GT(largest, 0.05);  // and not all zero
}

TEST(Multisine, IsSmoothWithBoundedSlope) {
  // |dy/dx_i| <= sum_k a_k 2 pi f_k <= 2 pi: a central difference never exceeds it.
  auto tree = testing::build(kYaml, 2);
  auto* m = tree->get<Mapping>("mapping");
  Vector x(2), xp(2), yp, ym;
  Rng rng(5);
  for (int k = 0; k < 500; ++k) {
    x << rng.uniform(-1, 1), rng.uniform(-1, 1);
    for (int i = 0; i < 2; ++i) {
      xp = x;
      xp[i] += 1e-5;
      m->read(xp, &yp);
      xp[i] -= 2e-5;
      m->read(xp, &ym);
      EXPECT_LE(((yp - ym) / 2e-5).cwiseAbs().maxCoeff(), 2 * M_PI + 1e-6);
    }
  }
}

TEST(Multisine, SameSeedSameFunctionAndEachRunItsOwn) {
  auto a = testing::build(kYaml, 3);
  auto b = testing::build(kYaml, 3);
  auto c = testing::build(kYaml, 4);
  Vector x(2), ya, yb, yc;
  x << 0.3, -0.7;
  a->get<Mapping>("mapping")->read(x, &ya);
  b->get<Mapping>("mapping")->read(x, &yb);
  c->get<Mapping>("mapping")->read(x, &yc);
  EXPECT_EQ(ya, yb);
  EXPECT_NE(ya, yc);
  a->get<Mapping>("mapping")->reset(1);
  Vector y1;
  a->get<Mapping>("mapping")->read(x, &y1);
  EXPECT_NE(ya, y1);
  a->get<Mapping>("mapping")->reset(0);
  a->get<Mapping>("mapping")->read(x, &y1);
  EXPECT_EQ(ya, y1);
}

TEST(Multisine, RejectsWrongInputSize) {
  auto tree = testing::build(kYaml, 1);
  Vector x(3), y;
  EXPECT_THROW(tree->get<Mapping>("mapping")->read(x, &y), ConfigError);
}

}  // namespace
}  // namespace grl
