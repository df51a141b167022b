// sampler/greedy and sampler/epsilon_greedy: rand_max tie-breaking and per-action epsilon.
#include <gtest/gtest.h>

#include <cmath>

#include "grl/samplers/sampler.h"
#include "policies/fakes.h"
#include "support/test_util.h"

namespace grl {
namespace {

using testing::vec;

TEST(GreedySampler, RandMaxBreaksTiesUniformlyOrTakesTheFirst) {
  auto random = testing::build("sampler:\n  type: sampler/greedy\n  rand_max: 1\n", 2);
  auto first = testing::build("sampler:\n  type: sampler/greedy\n  rand_max: 0\n", 2);
  const Vector values = vec({1, 3, 0, 3, 3});
  ActionType type;
  std::vector<int> counts(5, 0);
  const int n = 30000;
  for (int k = 0; k < n; ++k) {
    counts[random->get<Sampler>("sampler")->sample(1, values, &type)]++;
    EXPECT_EQ(first->get<Sampler>("sampler")->sample(1, values, &type), 1u);
  }
  EXPECT_EQ(counts[0] + counts[2], 0);
  for (int k : {1, 3, 4}) EXPECT_NEAR(counts[k] / double(n), 1 / 3.0, 4 * std::sqrt(2.0 / 9 / n)) << k;
  Vector dist;
  first->get<Sampler>("sampler")->distribution(values, &dist);
  EXPECT_EQ(dist, vec({0, 1, 0, 0, 0}));
}

TEST(EpsilonGreedySampler, PerActionEpsilonMatchesItsDistribution) {
  auto tree = testing::build("sampler:\n  type: sampler/epsilon_greedy\n  epsilon: [0.1, 0.4, 0.0, 0.2]\n", 3);
  auto* s = tree->get<Sampler>("sampler");
  const Vector values = vec({0, 0, 5, 0});
  // Independent: r ~ U(0,1); eligible = {a : r < eps_a}; uniform among them, else greedy (2).
  // r in [0, .1): {0, 1, 3} each 1/3; [.1, .2): {1, 3}; [.2, .4): {1}; [.4, 1): greedy.
  const Vector expected = vec({0.1 / 3, 0.1 / 3 + 0.1 / 2 + 0.2, 0.6, 0.1 / 3 + 0.1 / 2});
  Vector dist;
  s->distribution(values, &dist);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(dist[k], expected[k], 1e-12) << k;
  std::vector<int> counts(4, 0);
  const int n = 40000;
  ActionType type;
  for (int i = 0; i < n; ++i) counts[s->sample(1, values, &type)]++;
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(counts[k] / double(n), expected[k], 4 * std::sqrt(expected[k] * (1 - expected[k]) / n)) << k;
  }
}

}  // namespace
}  // namespace grl
