// The random streams (include/grl/core/rng.h): distributions, stream derivation, and the
// generator against an independent implementation of splitmix64 / xoshiro256** / FNV-1a.
#include "grl/core/rng.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "support/test_util.h"

namespace grl {
namespace {

// Published reference values: splitmix64 seeded with 0 (first two outputs) and FNV-1a 64.
TEST(Rng, MixingAndHashingMatchPublishedValues) {
  EXPECT_EQ(mix64(0), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(mix64(0x9e3779b97f4a7c15ULL), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(hash_string(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(hash_string("a"), 0xaf63dc4c8601ec8cULL);
}

// Values from an independent (Python) implementation of the documented construction:
// xoshiro256** whose state is filled by splitmix64 from the seed, and
// stream_seed = mix64(mix64(seed) ^ mix64(fnv1a(path) + 0x632be59bd9b4e019 (run + 1))).
TEST(Rng, GeneratorAndStreamSeedsAreStable) {
  Rng zero(0);
  EXPECT_EQ(zero.next(), 0x99ec5f36cb75f2b4ULL);
  EXPECT_EQ(zero.next(), 0xbf6e1f784956452aULL);
  EXPECT_EQ(zero.next(), 0x1a5f849d4933e6e0ULL);
  Rng other(12345);
  EXPECT_EQ(other.next(), 0xbe6a36374160d49bULL);
  EXPECT_EQ(stream_seed(0, "experiment/agent", 0), 0x7b474977067856c4ULL);
  EXPECT_EQ(stream_seed(42, "r", 3), 0xba07a6ee08ff155cULL);
}

TEST(Rng, UniformStatistics) {
  Rng rng(1);
  const int n = 100000;
  double sum = 0, sum2 = 0, lo = 1, hi = 0;
  int bins[10] = {};
  for (int k = 0; k < n; ++k) {
    const double u = rng.uniform();
    ASSERT_TRUE(u >= 0 && u < 1);
    sum += u;
    sum2 += u * u;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    ++bins[static_cast<int>(u * 10)];
  }
  EXPECT_NEAR(sum / n, 0.5, 5 / std::sqrt(12.0 * n));
  EXPECT_NEAR(sum2 / n - (sum / n) * (sum / n), 1 / 12.0, 0.002);
  for (int b : bins) EXPECT_NEAR(b / double(n), 0.1, 5 * std::sqrt(0.09 / n));
  EXPECT_LT(lo, 1e-3);
  EXPECT_GT(hi, 1 - 1e-3);
  // uniform(a, b)
  for (int k = 0; k < 1000; ++k) {
    const double x = rng.uniform(-3, -1);
    ASSERT_TRUE(x >= -3 && x < -1);
  }
}

TEST(Rng, NormalStatistics) {
  Rng rng(2);
  const int n = 100000;
  double sum = 0, sum2 = 0, sum4 = 0;
  for (int k = 0; k < n; ++k) {
    const double z = rng.normal(-1, 2);
    ASSERT_TRUE(std::isfinite(z));
    const double d = (z + 1) / 2;
    sum += d;
    sum2 += d * d;
    sum4 += d * d * d * d;
  }
  EXPECT_NEAR(sum / n, 0.0, 5 / std::sqrt(n));
  EXPECT_NEAR(sum2 / n, 1.0, 5 * std::sqrt(2.0 / n));
  EXPECT_NEAR(sum4 / n, 3.0, 5 * std::sqrt(96.0 / n));  // kurtosis of a normal
}

TEST(Rng, IntegerIsUniformAndInRange) {
  Rng rng(3);
  EXPECT_EQ(rng.integer(0), 0u);
  EXPECT_EQ(rng.integer(1), 0u);
  for (uint64_t n : {2ULL, 3ULL, 7ULL, 10ULL}) {
    const int draws = 70000;
    std::vector<int> counts(n);
    for (int k = 0; k < draws; ++k) {
      const uint64_t i = rng.integer(n);
      ASSERT_LT(i, n);
      ++counts[i];
    }
    const double p = 1.0 / static_cast<double>(n);
    for (int c : counts)
      EXPECT_NEAR(c / double(draws), p, 5 * std::sqrt(p * (1 - p) / draws)) << "n " << n;
  }
  // A large n that is not a power of two: the top half is reached as often as the bottom.
  const uint64_t big = (uint64_t(1) << 63) + 12345;
  int top = 0;
  for (int k = 0; k < 10000; ++k) top += rng.integer(big) >= big / 2;
  EXPECT_NEAR(top / 10000.0, 0.5, 5 * 0.5 / 100);
}

TEST(Rng, StreamsDifferByPathRunAndSeed) {
  std::set<uint64_t> seeds;
  for (const char* path :
       {"experiment/agent", "experiment/agent/policy", "experiment/environment", "a", "b"})
    for (uint64_t run = 0; run < 4; ++run)
      for (uint64_t seed : {0ULL, 1ULL, 2ULL}) seeds.insert(stream_seed(seed, path, run));
  EXPECT_EQ(seeds.size(), 5u * 4 * 3);
  // Streams from different seeds do not overlap in their first draws.
  Rng a(stream_seed(0, "x", 0)), b(stream_seed(0, "x", 1));
  std::set<uint64_t> first;
  for (int k = 0; k < 1000; ++k) first.insert(a.next());
  int shared = 0;
  for (int k = 0; k < 1000; ++k) shared += first.count(b.next());
  EXPECT_EQ(shared, 0);
  // Re-seeding restarts the stream.
  Rng c(7);
  const uint64_t x = c.next();
  c.next();
  c.seed_with(7);
  EXPECT_EQ(c.next(), x);
}

TEST(Rng, ObjectStreamsFollowPathAndRun) {
  auto tree = testing::build(
      "a: {type: random_generator/uniform}\nb: {type: random_generator/uniform}\n", 9);
  Configurable* a = tree->find("a");
  Configurable* b = tree->find("b");
  const double a0 = a->rng().uniform();
  EXPECT_NE(a0, b->rng().uniform());
  a->reset(2);
  const double a2 = a->rng().uniform();
  EXPECT_NE(a0, a2);
  EXPECT_EQ(a->run(), 2);
  a->reset(0);
  EXPECT_EQ(a->rng().uniform(), a0);
  // The object's stream is the documented one.
  Rng expected(stream_seed(9, "a", 2));
  a->reset(2);
  EXPECT_EQ(a->rng().next(), expected.next());
}

TEST(Rng, HashUniformIsDeterministicAndUniform) {
  EXPECT_EQ(hash_uniform(5, 17), hash_uniform(5, 17));
  EXPECT_NE(hash_uniform(5, 17), hash_uniform(5, 18));
  EXPECT_NE(hash_uniform(5, 17), hash_uniform(6, 17));
  double sum = 0;
  const int n = 50000;
  for (int k = 0; k < n; ++k) {
    const double u = hash_uniform(123, static_cast<uint64_t>(k));
    ASSERT_TRUE(u >= 0 && u < 1);
    sum += u;
  }
  EXPECT_NEAR(sum / n, 0.5, 5 / std::sqrt(12.0 * n));
}

}  // namespace
}  // namespace grl
