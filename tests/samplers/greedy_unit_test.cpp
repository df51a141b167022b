// sampler/greedy and sampler/epsilon_greedy (algorithm facts B.6): sampling frequencies with a
// fixed seed against the stated probabilities (5 sigma bounds), decay, per-action epsilon.
#include <gtest/gtest.h>

#include <cmath>

#include "grl/samplers/sampler.h"
#include "support/test_util.h"

namespace grl {
namespace {

Vector vec(std::initializer_list<double> values) {
  Vector v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double d : values) v[i++] = d;
  return v;
}

struct Counts {
  Vector freq;
  double exploratory = 0;
};

Counts sample_many(Sampler* s, const Vector& values, int n, double time = 1.0) {
  Counts c;
  c.freq = Vector::Zero(values.size());
  for (int k = 0; k < n; ++k) {
    ActionType type = ActionType::kUndefined;
    const size_t i = s->sample(time, values, &type);
    EXPECT_LT(i, static_cast<size_t>(values.size()));
    c.freq[static_cast<Eigen::Index>(i)] += 1;
    EXPECT_TRUE(type == ActionType::kGreedy || type == ActionType::kExploratory);
    c.exploratory += type == ActionType::kExploratory;
  }
  c.freq /= n;
  c.exploratory /= n;
  return c;
}

// |f - p| within 5 binomial standard deviations (exact for p = 0 or 1).
void expect_frequencies(const Vector& freq, const Vector& p, int n) {
  ASSERT_EQ(freq.size(), p.size());
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    const double sigma = std::sqrt(p[i] * (1 - p[i]) / n);
    EXPECT_NEAR(freq[i], p[i], 5 * sigma + 1e-12) << "index " << i;
  }
}

std::unique_ptr<ConfigTree> sampler(const std::string& yaml, uint64_t seed = 1) {
  return testing::build("s:\n" + yaml, seed);
}

TEST(GreedySampler, BreaksTiesUniformlyAtRandom) {
  auto tree = sampler("  type: sampler/greedy\n");
  auto* s = tree->get<Sampler>("s");
  ASSERT_NE(s, nullptr);
  const Vector values = vec({1, 3, 3, 0, 3});
  const int n = 30000;
  const Counts c = sample_many(s, values, n);
  const Vector p = vec({0, 1.0 / 3, 1.0 / 3, 0, 1.0 / 3});
  expect_frequencies(c.freq, p, n);
  EXPECT_EQ(c.exploratory, 0.0);
  Vector dist;
  s->distribution(values, &dist);
  EXPECT_TRUE(dist.isApprox(p, 1e-12)) << dist.transpose();
  // A unique maximum is always chosen.
  EXPECT_EQ(sample_many(s, vec({-1, -2, -0.5}), 100).freq, vec({0, 0, 1}));
}

TEST(GreedySampler, WithoutRandMaxTakesTheFirstMaximum) {
  auto tree = sampler("  type: sampler/greedy\n  rand_max: 0\n");
  auto* s = tree->get<Sampler>("s");
  const Vector values = vec({1, 3, 3, 0, 3});
  EXPECT_EQ(sample_many(s, values, 1000).freq, vec({0, 1, 0, 0, 0}));
  Vector dist;
  s->distribution(values, &dist);
  EXPECT_EQ(dist, vec({0, 1, 0, 0, 0}));
}

TEST(EpsilonGreedySampler, FrequenciesAreEpsilonOverActionsPlusTheRestOnTheMaxima) {
  auto tree = sampler("  type: sampler/epsilon_greedy\n  epsilon: 0.2\n");
  auto* s = tree->get<Sampler>("s");
  const Vector values = vec({0, 2, 1, 2});
  // eps / |A| = 0.05 everywhere, plus (1 - eps) / 2 on each of the two maxima.
  const Vector p = vec({0.05, 0.45, 0.05, 0.45});
  const int n = 40000;
  const Counts c = sample_many(s, values, n);
  expect_frequencies(c.freq, p, n);
  // A draw below epsilon is exploratory, even when it lands on a maximum.
  EXPECT_NEAR(c.exploratory, 0.2, 5 * std::sqrt(0.2 * 0.8 / n));
  Vector dist;
  s->distribution(values, &dist);
  EXPECT_TRUE(dist.isApprox(p, 1e-12)) << dist.transpose();
  // With rand_max 0 the greedy share goes to the first maximum.
  auto first = sampler("  type: sampler/epsilon_greedy\n  epsilon: 0.2\n  rand_max: 0\n");
  const Vector p1 = vec({0.05, 0.85, 0.05, 0.05});
  expect_frequencies(sample_many(first->get<Sampler>("s"), values, n).freq, p1, n);
  first->get<Sampler>("s")->distribution(values, &dist);
  EXPECT_TRUE(dist.isApprox(p1, 1e-12)) << dist.transpose();
}

TEST(EpsilonGreedySampler, DecaysEpsilonAtEpisodeStartsDownToTheMinimum) {
  auto tree = sampler(
      "  type: sampler/epsilon_greedy\n  epsilon: 0.4\n  decay_rate: 0.5\n  decay_min: 0.1\n");
  auto* s = tree->get<Sampler>("s");
  const Vector values = vec({0, 1});
  Vector dist;
  auto explore_share = [&] {
    s->distribution(values, &dist);
    return 2 * dist[0];  // = decay * epsilon
  };
  EXPECT_NEAR(explore_share(), 0.4, 1e-12);  // before any episode
  ActionType type;
  const double expected[] = {0.2, 0.1, 0.05, 0.04, 0.04};  // decay 0.5, 0.25, 0.125, 0.1, 0.1
  for (double e : expected) {
    s->sample(0.0, values, &type);  // time 0: an episode start, applied before the action
    EXPECT_NEAR(explore_share(), e, 1e-12);
    s->sample(0.5, values, &type);  // later steps do not decay
    s->sample(3.0, values, &type);
    EXPECT_NEAR(explore_share(), e, 1e-12);
  }
  // The empirical share follows.
  const int n = 40000;
  expect_frequencies(sample_many(s, values, n).freq, vec({0.02, 0.98}), n);
  // A reset (new run) restores the full epsilon.
  s->reset(1);
  EXPECT_NEAR(explore_share(), 0.4, 1e-12);
  s->sample(0.0, values, &type);
  EXPECT_NEAR(explore_share(), 0.2, 1e-12);
}

TEST(EpsilonGreedySampler, PerActionEpsilon) {
  auto tree = sampler("  type: sampler/epsilon_greedy\n  epsilon: [0.1, 0.5, 0.0, 0.3]\n");
  auto* s = tree->get<Sampler>("s");
  const Vector values = vec({0, 0, 5, 1});
  // r ~ U(0,1); actions with r < eps_a are eligible, one is picked uniformly:
  //   r in [0, 0.1): {0, 1, 3}, 0.1/3 each; [0.1, 0.3): {1, 3}, 0.1 each; [0.3, 0.5): {1}, 0.2;
  //   r >= 0.5: greedy (action 2).
  const Vector p = vec({0.1 / 3, 0.1 / 3 + 0.1 + 0.2, 0.5, 0.1 / 3 + 0.1});
  Vector dist;
  s->distribution(values, &dist);
  EXPECT_TRUE(dist.isApprox(p, 1e-12)) << dist.transpose();
  EXPECT_NEAR(dist.sum(), 1.0, 1e-12);
  const int n = 40000;
  expect_frequencies(sample_many(s, values, n).freq, p, n);
  // The vector must match the number of actions.
  ActionType type;
  EXPECT_THROW(s->sample(1.0, vec({1, 2}), &type), ConfigError);
}

TEST(EpsilonGreedySampler, EpsilonIsOnline) {
  auto tree = sampler("  type: sampler/epsilon_greedy\n  epsilon: 0.1\n");
  auto* s = tree->get<Sampler>("s");
  s->walk(Configuration{{"epsilon", Vector::Constant(1, 0.6)}});
  Vector dist;
  s->distribution(vec({1, 0, 0}), &dist);
  EXPECT_NEAR(dist[1], 0.2, 1e-12);
  EXPECT_NEAR(dist[0], 0.6, 1e-12);
}

TEST(EpsilonGreedySampler, SameSeedSameChoicesOtherSeedOtherChoices) {
  auto choices = [](uint64_t seed) {
    auto tree = sampler("  type: sampler/epsilon_greedy\n  epsilon: 0.5\n", seed);
    auto* s = tree->get<Sampler>("s");
    std::vector<size_t> out;
    ActionType type;
    for (int k = 0; k < 200; ++k) out.push_back(s->sample(1.0, vec({0, 0, 1, 1}), &type));
    return out;
  };
  EXPECT_EQ(choices(4), choices(4));
  EXPECT_NE(choices(4), choices(5));
}

}  // namespace
}  // namespace grl
