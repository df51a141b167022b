// random_generator/uniform and random_generator/normal.
#include <gtest/gtest.h>

#include <cmath>

#include "grl/misc/random_generator.h"
#include "support/test_util.h"

namespace grl {
namespace {

TEST(UniformGenerator, DrawsFromTheInterval) {
  auto tree = testing::build("g: {type: random_generator/uniform, lower: -2, upper: 6}\n");
  auto* g = tree->get<RandomGenerator>("g");
  ASSERT_NE(g, nullptr);
  const int n = 20000;
  double sum = 0, sum2 = 0, lo = kInf, hi = -kInf;
  for (int k = 0; k < n; ++k) {
    const double x = g->get();
    sum += x;
    sum2 += x * x;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  EXPECT_GE(lo, -2.0);
  EXPECT_LT(hi, 6.0);
  EXPECT_LT(lo, -1.99);
  EXPECT_GT(hi, 5.99);
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 2.0, 5 * 8 / std::sqrt(12.0 * n));
  EXPECT_NEAR(var, 64 / 12.0, 0.2);
  // Defaults: U(0, 1).
  auto unit = testing::build("g: {type: random_generator/uniform}\n");
  const double x = unit->get<RandomGenerator>("g")->get();
  EXPECT_TRUE(x >= 0 && x < 1);
}

TEST(NormalGenerator, MeanAndStandardDeviation) {
  auto tree = testing::build("g: {type: random_generator/normal, mu: 3, sigma: 0.5}\n");
  auto* g = tree->get<RandomGenerator>("g");
  const int n = 20000;
  double sum = 0, sum2 = 0;
  int within = 0;
  for (int k = 0; k < n; ++k) {
    const double x = g->get();
    sum += x;
    sum2 += (x - 3) * (x - 3);
    within += std::fabs(x - 3) < 0.5;
  }
  EXPECT_NEAR(sum / n, 3.0, 5 * 0.5 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.5, 5 * 0.5 / std::sqrt(2.0 * n));
  // 68.27% within one standard deviation.
  EXPECT_NEAR(within / double(n), 0.6827, 5 * std::sqrt(0.6827 * 0.3173 / n));
}

TEST(RandomGenerators, StreamsDependOnSeedAndPath) {
  auto draws = [](const std::string& yaml, uint64_t seed, const std::string& path) {
    auto tree = testing::build(yaml, seed);
    std::vector<double> out;
    for (int k = 0; k < 10; ++k) out.push_back(tree->get<RandomGenerator>(path)->get());
    return out;
  };
  const std::string two =
      "a: {type: random_generator/uniform}\nb: {type: random_generator/uniform}\n";
  EXPECT_EQ(draws(two, 1, "a"), draws(two, 1, "a"));
  EXPECT_NE(draws(two, 1, "a"), draws(two, 1, "b"));
  EXPECT_NE(draws(two, 1, "a"), draws(two, 2, "a"));
  // Adding another object does not change a's numbers.
  EXPECT_EQ(draws(two, 1, "a"), draws("a: {type: random_generator/uniform}\n", 1, "a"));
}

TEST(RandomGenerators, BadParametersAreConfigurationErrors) {
  EXPECT_NE(testing::build_error("g: {type: random_generator/uniform, lower: 2, upper: 1}\n"), "");
  EXPECT_NE(testing::build_error("g: {type: random_generator/normal, sigma: -1}\n"), "");
}

}  // namespace
}  // namespace grl
