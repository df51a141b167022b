// Samplers checked statistically with fixed seeds: softmax probabilities, the Ornstein-Uhlenbeck
// noise (autocorrelation, stationary variance, how it moves the action), AC-OU persistence and
// PADA's constrained action set.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "grl/discretizers/discretizer.h"
#include "grl/samplers/sampler.h"
#include "grl/signals/signal.h"
#include "policies/fakes.h"
#include "support/test_util.h"

namespace grl {
namespace {

using testing::vec;

// 9 actions -2, -1.5, ..., 2 and a sampler configured from `sampler_yaml`.
struct SamplerSetup {
  std::unique_ptr<ConfigTree> tree;
  Sampler* sampler;
  Discretizer* discretizer;
  VectorSignal* signal;
  VectorSignal* signal2;

  SamplerSetup(const std::string& sampler_yaml, uint64_t seed = 1) {
    tree = testing::build(R"(
discretizer:
  type: discretizer/uniform
  min: [-2]
  max: [2]
  steps: [9]
state:
  type: signal/vector
state2:
  type: signal/vector
sampler:
)" + sampler_yaml, seed);
    sampler = tree->get<Sampler>("sampler");
    discretizer = tree->get<Discretizer>("discretizer");
    signal = tree->get<VectorSignal>("state");
    signal2 = tree->get<VectorSignal>("state2");
  }
  double action(size_t k) const { return discretizer->options(Vector())[k][0]; }
  size_t index(double a) const { return discretizer->discretize(vec({a})); }
};

// Values that make action `best` the unique greedy one.
Vector favour(size_t best, size_t n = 9) {
  Vector v(static_cast<Eigen::Index>(n));
  for (size_t k = 0; k < n; ++k) v[static_cast<Eigen::Index>(k)] = -std::abs(double(k) - double(best));
  return v;
}

TEST(SoftmaxSampler, DistributionAndFrequenciesMatchTheBoltzmannProbabilities) {
  auto tree = testing::build("sampler:\n  type: sampler/softmax\n  tau: 0.5\n", 3);
  auto* s = tree->get<Sampler>("sampler");
  const Vector values = vec({1, 2, 3, 2.5});
  Vector expected(4);
  for (int k = 0; k < 4; ++k) expected[k] = std::exp(values[k] / 0.5);
  expected /= expected.sum();
  Vector dist;
  s->distribution(values, &dist);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(dist[k], expected[k], 1e-12);
  const int n = 40000;
  Vector counts = Vector::Zero(4);
  ActionType type;
  for (int i = 0; i < n; ++i) counts[static_cast<Eigen::Index>(s->sample(1, values, &type))] += 1;
  EXPECT_EQ(type, ActionType::kExploratory);
  for (int k = 0; k < 4; ++k) {
    const double se = std::sqrt(expected[k] * (1 - expected[k]) / n);
    EXPECT_NEAR(counts[k] / n, expected[k], 4 * se) << k;
  }
}

TEST(SoftmaxSampler, EntriesFarBelowTheMaximumHaveZeroProbability) {
  auto tree = testing::build("sampler:\n  type: sampler/softmax\n  tau: 0.5\n");
  Vector dist;
  // v / tau - max = [0, -99.8, -100]
  tree->get<Sampler>("sampler")->distribution(vec({0, -49.9, -50}), &dist);
  EXPECT_GT(dist[1], 0);   // -99.8 > -100: kept (tiny)
  EXPECT_EQ(dist[2], 0);   // exactly -100: cut
}

TEST(OuSampler, NoiseIsAnOrnsteinUhlenbeckProcessThatShiftsTheGreedyAction) {
  SamplerSetup s(R"(
  type: sampler/ornstein_ohlenbeck
  discretizer: discretizer
  theta: [0.1]
  sigma: [0.2]
  pub_sub_ou_state: state
)", 5);
  const Vector values = favour(4);  // greedy action 0
  ActionType type;
  const int n = 40000;
  double sq = 0, lag = 0, prev = 0;
  int shifted = 0;
  s.sampler->sample(0, values, &type);
  for (int t = 1; t <= n; ++t) {
    const size_t k = s.sampler->sample(t, values, &type);
    const double noise = s.signal->get()[0];
    // The action is the grid point nearest to greedy + scale * n, scale = 2.
    ASSERT_EQ(k, s.index(0 + 2 * noise)) << t;
    ASSERT_EQ(type, k == 4 ? ActionType::kGreedy : ActionType::kExploratory);
    shifted += k != 4;
    if (t > 100) {
      sq += noise * noise;
      lag += noise * prev;
    }
    prev = noise;
  }
  const double var = sq / (n - 100);
  EXPECT_NEAR(var, 0.04 / (1 - 0.81), 0.02);    // sigma^2 / (1 - (1 - theta)^2)
  EXPECT_NEAR(lag / (n - 100) / var, 0.9, 0.01);  // lag-1 autocorrelation 1 - theta
  EXPECT_GT(shifted, n / 2);
}

TEST(OuSampler, NoiseRestartsAtTheCenterEachEpisode) {
  SamplerSetup s(R"(
  type: sampler/ornstein_ohlenbeck
  discretizer: discretizer
  theta: [0]
  sigma: [0.5]
  center: [0.25]
  pub_sub_ou_state: state
)", 6);
  ActionType type;
  double sum = 0, sq = 0;
  const int episodes = 5000;
  for (int e = 0; e < episodes; ++e) {
    s.sampler->sample(0, favour(4), &type);
    const double first = s.signal->get()[0];  // center + one N(0, 0.5) step
    sum += first;
    sq += (first - 0.25) * (first - 0.25);
    for (int t = 1; t < 10; ++t) s.sampler->sample(t, favour(4), &type);
  }
  EXPECT_NEAR(sum / episodes, 0.25, 0.03);
  EXPECT_NEAR(std::sqrt(sq / episodes), 0.5, 0.02);
}

TEST(EpsilonOuSampler, AppliesTheEvolvingNoiseOnlyWithProbabilityEpsilon) {
  SamplerSetup s(R"(
  type: sampler/epsilon_ornstein_ohlenbeck
  discretizer: discretizer
  theta: [0.2]
  sigma: [0.3]
  epsilon: 0.2
  pub_sub_ou_state: state
)", 7);
  const Vector values = favour(2);  // greedy -1
  ActionType type;
  const int n = 40000;
  int moved = 0, would_move = 0;
  s.sampler->sample(0, values, &type);
  for (int t = 1; t <= n; ++t) {
    const size_t k = s.sampler->sample(t, values, &type);
    const size_t perturbed = s.index(-1 + 2 * s.signal->get()[0]);  // scale = max(2 - 0, 0 + 2)
    would_move += perturbed != 2;
    if (k != 2) {
      ++moved;
      ASSERT_EQ(k, perturbed);
      ASSERT_EQ(type, ActionType::kExploratory);
    }
  }
  const double q = double(would_move) / n;
  EXPECT_GT(q, 0.3);
  EXPECT_NEAR(double(moved) / n, 0.2 * q, 4 * std::sqrt(0.2 * q / n));
}

TEST(AcOuSampler, ExplorationsPerturbThePreviousActionSoActionsPersist) {
  SamplerSetup s(R"(
  type: sampler/ac_ornstein_ohlenbeck
  discretizer: discretizer
  theta: [0]
  sigma: [0.1]
  epsilon: 1
  pub_sub_ou_state: state
)", 8);
  const Vector values = favour(8);  // greedy 2
  ActionType type;
  EXPECT_EQ(s.sampler->sample(0, values, &type), 8u);  // the first action of an episode is greedy
  EXPECT_EQ(type, ActionType::kGreedy);
  EXPECT_EQ(s.signal->get(), vec({2}));
  // Every later step is a perturbation of the previous action with sd scale*sigma = 0.2: the
  // actions random-walk one grid step (0.5) at a time, independent of the greedy choice.
  double prev = 2, total = 0;
  std::map<size_t, int> seen;
  const int n = 20000;
  for (int t = 1; t <= n; ++t) {
    const double a = s.action(s.sampler->sample(t, values, &type));
    ASSERT_LE(std::abs(a - prev), 1.0 + 1e-12);  // |N(0, 0.2)| > 0.75 is a 1.6e-4 event per step
    total += std::abs(a - prev);
    prev = a;
    seen[s.index(a)]++;
  }
  // P(step) = P(|N(0, 0.2)| > 0.25) ~ 0.21 away from the edges: mean |step| ~ 0.5 * 0.21.
  EXPECT_NEAR(total / n, 0.105, 0.02);
  EXPECT_EQ(seen.size(), 9u);  // the walk covers the whole range
}

TEST(AcOuSampler, WithoutExplorationItIsGreedy) {
  SamplerSetup s(R"(
  type: sampler/ac_ornstein_ohlenbeck
  discretizer: discretizer
  epsilon: 0
)", 9);
  ActionType type;
  for (int t = 0; t < 100; ++t) EXPECT_EQ(s.sampler->sample(t, favour(3), &type), 3u);
}

TEST(PadaSampler, ChoicesStayWithinDeltaOfThePreviousAction) {
  SamplerSetup s(R"(
  type: sampler/pada
  discretizer: discretizer
  delta: [0.5]
  epsilon: [0.3]
  pub_sub_pada_state: state
)", 10);
  ActionType type;
  EXPECT_EQ(s.sampler->sample(0, favour(8), &type), 8u);  // unconstrained at the start
  double prev = 2;
  for (int t = 1; t < 20000; ++t) {
    const Vector values = favour(t % 400 < 200 ? 0 : 8);  // the greedy target jumps between ends
    const double a = s.action(s.sampler->sample(t, values, &type));
    ASSERT_LE(std::abs(a - prev), 0.5 + 1e-12) << t;
    prev = a;
    ASSERT_EQ(s.signal->get(), vec({a}));
  }
}

TEST(PadaSampler, ExploresUniformlyWithinTheConstrainedSet) {
  SamplerSetup s(R"(
  type: sampler/pada
  discretizer: discretizer
  delta: [0.5]
  epsilon: [0.3]
  pub_sub_pada_state: state
)", 11);
  ActionType type;
  s.sampler->sample(0, favour(8), &type);
  std::map<double, int> counts;
  const int n = 30000;
  for (int t = 1; t <= n; ++t) {
    s.signal->set(vec({0}));  // another component holds the previous action at 0
    counts[s.action(s.sampler->sample(t, favour(8), &type))]++;
  }
  EXPECT_EQ(counts.size(), 3u);
  // Greedy within {-0.5, 0, 0.5} is 0.5; explorations are uniform over the three.
  const double pe = 0.3 / 3, pg = 0.7 + 0.3 / 3;
  EXPECT_NEAR(counts[-0.5] / double(n), pe, 4 * std::sqrt(pe * (1 - pe) / n));
  EXPECT_NEAR(counts[0] / double(n), pe, 4 * std::sqrt(pe * (1 - pe) / n));
  EXPECT_NEAR(counts[0.5] / double(n), pg, 4 * std::sqrt(pg * (1 - pg) / n));
  Vector dist;
  s.signal->set(vec({0}));
  s.sampler->distribution(favour(8), &dist);
  EXPECT_NEAR(dist[3], pe, 1e-12);
  EXPECT_NEAR(dist[4], pe, 1e-12);
  EXPECT_NEAR(dist[5], pg, 1e-12);
  EXPECT_NEAR(dist.sum(), 1, 1e-12);
}

TEST(EpsilonPadaSampler, ExploitsWithoutConstraintAndExploresWithin) {
  SamplerSetup s(R"(
  type: sampler/epsilon_pada
  discretizer: discretizer
  delta: [0.5]
  epsilon: [0.3]
  pub_sub_pada_state: state
)", 12);
  ActionType type;
  s.sampler->sample(0, favour(8), &type);
  std::map<double, int> counts;
  const int n = 30000;
  for (int t = 1; t <= n; ++t) {
    s.signal->set(vec({0}));
    counts[s.action(s.sampler->sample(t, favour(8), &type))]++;
  }
  EXPECT_EQ(counts.size(), 4u);  // greedy 2, explorations -0.5, 0, 0.5
  const double pe = 0.1;
  EXPECT_NEAR(counts[2] / double(n), 0.7, 4 * std::sqrt(0.21 / n));
  for (double a : {-0.5, 0.0, 0.5}) EXPECT_NEAR(counts[a] / double(n), pe, 4 * std::sqrt(0.09 / n)) << a;
  Vector dist;
  s.signal->set(vec({0}));
  s.sampler->distribution(favour(8), &dist);
  EXPECT_NEAR(dist[8], 0.7, 1e-12);
  EXPECT_NEAR(dist[3] + dist[4] + dist[5], 0.3, 1e-12);
}

TEST(PadaOuSampler, FollowsTheNoisyTargetWithinTheConstraint) {
  SamplerSetup s(R"(
  type: sampler/pada_ornstein_ohlenbeck
  discretizer: discretizer
  theta: [0.3]
  sigma: [0.0]
  pada:
    type: sampler/pada
    discretizer: discretizer
    delta: [0.5]
    epsilon: [0]
  pub_new_action: state2
)", 13);
  ActionType type;
  // Without noise the target is the greedy action: reached one delta step at a time.
  EXPECT_EQ(s.action(s.sampler->sample(0, favour(0), &type)), -2);
  std::vector<double> walk;
  for (int t = 1; t <= 10; ++t) walk.push_back(s.action(s.sampler->sample(t, favour(8), &type)));
  EXPECT_EQ(walk, (std::vector<double>{-1.5, -1, -0.5, 0, 0.5, 1, 1.5, 2, 2, 2}));
  EXPECT_EQ(s.signal2->get(), vec({2}));  // the published target
}

TEST(PadaOuSampler, NoisyChoicesNeverJumpMoreThanDelta) {
  SamplerSetup s(R"(
  type: sampler/pada_ornstein_ohlenbeck
  discretizer: discretizer
  theta: [0.2]
  sigma: [0.5]
  pada:
    type: sampler/pada
    discretizer: discretizer
    delta: [0.5]
  pub_new_action: state2
)", 14);
  ActionType type;
  double prev = s.action(s.sampler->sample(0, favour(4), &type));
  int moves = 0;
  for (int t = 1; t < 5000; ++t) {
    const double a = s.action(s.sampler->sample(t, favour(4), &type));
    ASSERT_LE(std::abs(a - prev), 0.5 + 1e-12);
    // It moves towards the published target when that is farther than delta.
    const double target = s.signal2->get()[0];
    if (std::abs(std::clamp(target, -2.0, 2.0) - prev) > 0.5 + 1e-9) {
      EXPECT_LT(std::abs(target - a), std::abs(target - prev));
    }
    moves += a != prev;
    prev = a;
  }
  EXPECT_GT(moves, 500);
}

}  // namespace
}  // namespace grl
