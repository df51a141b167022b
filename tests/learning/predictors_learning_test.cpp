// Learning results of the predictors on their sample configurations (fixed seeds).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "grl/core/tree.h"
#include "grl/environments/environment.h"
#include "grl/experiments/experiment.h"
#include "grl/policies/policy.h"
#include "grl/projectors/projector.h"
#include "grl/representations/representation.h"
#include "support/test_util.h"

namespace grl::testing {
namespace {

using Overrides = std::vector<std::pair<std::string, std::string>>;

std::unique_ptr<ConfigTree> load(const std::string& cfg, uint64_t seed,
                                 const Overrides& overrides = {}) {
  ConfigTree::Options options;
  options.seed = seed;
  options.seed_given = true;
  auto tree = std::make_unique<ConfigTree>(options);
  tree->load_file(source_path(cfg));
  tree->override_value("experiment/output", "''");
  for (const auto& [path, value] : overrides) tree->override_value(path, value);
  tree->instantiate();
  return tree;
}

// Test-episode returns (one per test episode).
std::vector<double> learn(const std::string& cfg, int64_t learning_episodes, uint64_t seed,
                          Overrides overrides = {}) {
  // test_interval 10: 10 learning episodes, then a test episode
  overrides.emplace_back("experiment/trials",
                         std::to_string(learning_episodes + learning_episodes / 10));
  auto tree = load(cfg, seed, overrides);
  const Vector curve = tree->get<Experiment>("experiment")->run();
  return std::vector<double>(curve.data(), curve.data() + curve.size());
}

double best(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

// Swing-up from hanging down: a test return better than -1100 within 400 learning episodes
// (SARSA with the same tile coding reaches about -850 by then).
class SwingUp : public ::testing::TestWithParam<const char*> {};

TEST_P(SwingUp, TestReturnBetterThanMinus1100Within400LearningEpisodes) {
  const std::vector<double> curve =
      learn(std::string("cfg/pendulum/") + GetParam() + ".yaml", 400, 1);
  ASSERT_EQ(curve.size(), 40u);
  EXPECT_LT(curve.front(), -2000) << "the first test should still fail to swing up";
  EXPECT_GT(best(curve), -1100);
}

INSTANTIATE_TEST_SUITE_P(Predictors, SwingUp,
                         ::testing::Values("expected_sarsa_tc", "qv_tc", "advantage_tc", "ggq_tc"));

// Actor-critics on the swing-up: from about -3600 (first test) to better than -1000.
class ActorCriticSwingUp : public ::testing::TestWithParam<std::pair<const char*, int>> {};

TEST_P(ActorCriticSwingUp, ImprovesClearly) {
  const auto [name, episodes] = GetParam();
  const std::vector<double> curve =
      learn(std::string("cfg/pendulum/") + name + ".yaml", episodes, 1);
  EXPECT_LT(curve.front(), -2000);
  EXPECT_GT(best(curve), -1000);
  EXPECT_GT(best(curve) - curve.front(), 2000);
}

INSTANTIATE_TEST_SUITE_P(Predictors, ActorCriticSwingUp,
                         ::testing::Values(std::make_pair("ac_tc", 200),
                                           std::make_pair("ac_probability_tc", 200),
                                           std::make_pair("ac_q_tc", 300),
                                           std::make_pair("ac_qv_tc", 400),
                                           std::make_pair("dpg_tc", 300)),
                         [](const auto& info) { return std::string(info.param.first); });

// Cart-double-pole balancing with an actor-critic: 100-step episodes with at most 6.2 reward per
// step; a test return above 550 within 2,500 trials (the reference reaches about 585).
TEST(CartDoublePoleActorCritic, TestReturnAbove550Within2500Trials) {
  auto tree = load("cfg/cart_double_pole/ac_tc.yaml", 1, {{"experiment/trials", "2500"}});
  const Vector curve = tree->get<Experiment>("experiment")->run();
  ASSERT_GT(curve.size(), 0);
  EXPECT_GT(curve.maxCoeff(), 550);
}

// Policy evaluation: after learning, V(s) agrees with the discounted Monte-Carlo return of the
// (deterministic) policy from s within 5%.
TEST(TdPolicyEvaluation, LearnedValuesAgreeWithMonteCarloReturnsWithin5Percent) {
  auto tree = load("cfg/pendulum/td_rbf.yaml", 1);
  tree->get<Experiment>("experiment")->run();

  auto* env = tree->get<Environment>("experiment/environment");
  auto* policy = tree->get<Policy>("experiment/agent/policy");
  auto* projector = tree->get<Projector>("experiment/agent/predictor/projector");
  auto* v = tree->get<Representation>("experiment/agent/predictor/representation");
  ASSERT_TRUE(env && policy && projector && v);
  const double gamma = 0.97;
  constexpr int kHorizon = 700;  // gamma^600 ~ 1e-8: the tail beyond is negligible
  double total_error = 0, worst = 0;
  int count = 0;
  for (int rollout = 0; rollout < 20; ++rollout) {
    Observation obs;
    env->start(0, &obs);
    std::vector<Vector> states;
    std::vector<double> rewards;
    Action a;
    for (int k = 0; k < kHorizon; ++k) {
      states.push_back(obs.v);
      policy->act(k, obs, &a);
      double r = 0;
      int terminal = 0;
      env->step(a.v, &obs, &r, &terminal);  // past the timeout: the value is of the endless task
      rewards.push_back(r);
    }
    for (int t = 0; t <= 100; t += 25) {
      double g = 0;
      for (int k = kHorizon - 1; k >= t; --k) g = rewards[static_cast<size_t>(k)] + gamma * g;
      Projection p;
      projector->project(states[static_cast<size_t>(t)], &p);
      const double error = std::fabs(v->value(p) - g) / std::fabs(g);
      total_error += error;
      worst = std::max(worst, error);
      ++count;
    }
  }
  EXPECT_LT(total_error / count, 0.05);
  EXPECT_LT(worst, 0.15);
}

}  // namespace
}  // namespace grl::testing
