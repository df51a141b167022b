// Learning and planning results of the model-based methods on their sample configurations
// (fixed seeds): value iteration through the true model, tree search, Dyna with a learned model,
// and black-box policy search.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "grl/agents/agent.h"
#include "grl/core/tree.h"
#include "grl/environments/environment.h"
#include "grl/experiments/experiment.h"
#include "solvers/model_test_util.h"
#include "support/test_util.h"

namespace grl::testing {
namespace {

using Overrides = std::vector<std::pair<std::string, std::string>>;

std::unique_ptr<ConfigTree> load(const std::string& cfg, uint64_t seed, const Overrides& overrides = {}) {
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

std::vector<double> curve(const std::string& cfg, uint64_t seed, const Overrides& overrides = {}) {
  auto tree = load(cfg, seed, overrides);
  const Vector c = tree->get<Experiment>("experiment")->run();
  return std::vector<double>(c.data(), c.data() + c.size());
}

// Q-iteration with triangular RBFs on a 51x51x3 grid through the true model: the greedy policy
// swings up with a return within 5% of -797 (the reference's 101x101x3 result).
TEST(FullQi, PendulumSwingUpWithinFivePercentOfTheReference) {
  // 3 episodes of 20 sweeps each (about -963, then -825 once converged; a 41x41 or 45x45 grid
  // only reaches about -981, 61x61 about -807).
  const std::vector<double> c = curve("cfg/pendulum/qi_rbf.yaml", 1, {{"experiment/trials", "3"}});
  ASSERT_EQ(c.size(), 3u);
  EXPECT_LT(c.front(), c.back() - 50) << "20 sweeps are not yet enough";
  EXPECT_NEAR(c.back(), -797, 0.05 * 797);
}

// Upright distance of a swing-up observation (phi = pi is upright).
double upright(const Vector& obs) { return std::fabs(obs[0] - M_PI); }

// One greedy episode with the test agent; returns the return and the observations.
double run_episode(ConfigTree& tree, std::vector<Vector>* observations) {
  auto* env = tree.get<Environment>("experiment/environment");
  auto* agent = tree.get<Agent>("experiment/test_agent");
  Observation obs;
  Action action;
  env->start(1, &obs);
  agent->start(obs, &action);
  observations->push_back(obs.v);
  double ret = 0;
  int terminal = 0;
  while (terminal == 0) {
    double r = 0;
    const double tau = env->step(action.v, &obs, &r, &terminal);
    ret += r;
    observations->push_back(obs.v);
    if (terminal == 2) agent->end(tau, obs, r); else agent->step(tau, obs, r, &action);
  }
  return ret;
}

class TreeSearch : public ::testing::TestWithParam<const char*> {};

// From hanging down, the search through the true model brings the pendulum up and keeps it there.
TEST_P(TreeSearch, SwingsThePendulumUpWithinTheEpisode) {
  auto tree = load(std::string("cfg/pendulum/") + GetParam() + ".yaml", 1);
  std::vector<Vector> obs;
  const double ret = run_episode(*tree, &obs);
  ASSERT_EQ(obs.size(), 101u);
  EXPECT_GT(upright(obs.front()), 3.1);
  double last = 0;
  for (size_t k = 80; k < obs.size(); ++k) last = std::max(last, upright(obs[k]));
  EXPECT_LT(last, 0.3) << "the last 20 steps stay within 0.3 rad of upright";
  EXPECT_GT(ret, -1500);  // hanging still costs about -4900; mcts reaches about -1300, uct -1300
}

INSTANTIATE_TEST_SUITE_P(Pendulum, TreeSearch, ::testing::Values("mcts", "uct"));

// Dyna with a learned LLR model against plain SARSA with the same tile coding, both after 30 real
// learning episodes (3 greedy tests): the best test return of Dyna is clearly better.
TEST(Dyna, LearnedModelBeatsPlainSarsaAfterTheSameRealEpisodes) {
  const Overrides trials = {{"experiment/trials", "33"}};
  const std::vector<double> dyna = curve("cfg/pendulum/dyna_llr.yaml", 1, trials);
  const std::vector<double> sarsa = curve("cfg/pendulum/sarsa_tc.yaml", 1, trials);
  ASSERT_EQ(dyna.size(), 3u);
  ASSERT_EQ(sarsa.size(), 3u);
  const double best_dyna = *std::max_element(dyna.begin(), dyna.end());
  const double best_sarsa = *std::max_element(sarsa.begin(), sarsa.end());
  // Seeds 1-3: dyna about -820 to -860, sarsa about -3300 to -4100.
  EXPECT_GT(best_dyna, -1000);
  EXPECT_GT(best_dyna, best_sarsa + 1000) << "dyna " << best_dyna << ", sarsa " << best_sarsa;
}

TEST(Dyna, SynchronousPlanningIsDeterministic) {
  const Overrides few = {{"experiment/trials", "11"}, {"experiment/agent/planning_steps", "5"}};
  EXPECT_EQ(curve("cfg/pendulum/dyna_llr.yaml", 4, few), curve("cfg/pendulum/dyna_llr.yaml", 4, few));
}

// threads > 0: planning runs in background threads while the agent acts (results depend on thread
// timing, so only what must hold in every schedule is checked).
TEST(Dyna, BackgroundThreadsPlanWhileTheAgentActs) {
  auto tree = load("cfg/pendulum/dyna_llr.yaml", 1, {{"experiment/trials", "11"}, {"experiment/agent/threads", "2"}});
  const Vector c = tree->get<Experiment>("experiment")->run();
  ASSERT_EQ(c.size(), 1);
  EXPECT_TRUE(std::isfinite(c[0]));
  std::ostringstream report;
  tree->get<Agent>("experiment/agent")->report(report);
  std::istringstream in(report.str());
  double real_reward = 0, planning_reward = 0, planned = 0;
  ASSERT_TRUE(static_cast<bool>(in >> real_reward >> planning_reward >> planned)) << report.str();
  EXPECT_LT(real_reward, 0);
  EXPECT_GT(planned, 0) << "the background threads planned no step";
}

// CMA-ES over an ANN policy on cart-pole balancing: a test return of at least 40 within 10,000
// trials (the reference reaches about 41.5).
TEST(BlackBox, CmaAnnBalancesTheCartPole) {
  const std::vector<double> c = curve("cfg/cart_pole/cma_ann.yaml", 1);
  ASSERT_FALSE(c.empty());
  EXPECT_GE(*std::max_element(c.begin(), c.end()), 40);
}

}  // namespace
}  // namespace grl::testing
