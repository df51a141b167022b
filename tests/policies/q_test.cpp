// mapping/policy/value/q/bounded and mapping/policy/value/q/ucb against hand-computed choices.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "grl/discretizers/discretizer.h"
#include "grl/policies/policy.h"
#include "grl/samplers/sampler.h"
#include "policies/fakes.h"
#include "support/test_util.h"

namespace grl {
namespace {

using testing::vec;

// Discretizer and sampler from YAML; projector and representation hand-built (Q = f([s, a])).
struct Fixture {
  std::unique_ptr<ConfigTree> tree;
  testing::IdentityProjector projector;
  testing::FunctionRepresentation q, visits;
  std::unique_ptr<ValuePolicy> policy;

  Fixture(const std::string& type, const std::string& discretizer_steps, Configuration extra = {}) {
    tree = testing::build(R"(
discretizer:
  type: discretizer/uniform
  min: [-2]
  max: [2]
  steps: [)" + discretizer_steps + R"(]
sampler:
  type: sampler/greedy
)");
    Configuration c = extra;
    c.set("discretizer", tree->find("discretizer"));
    c.set("projector", static_cast<Configurable*>(&projector));
    c.set("representation", static_cast<Configurable*>(&q));
    c.set("sampler", tree->find("sampler"));
    c.set("visit_representation", static_cast<Configurable*>(&visits));
    policy = testing::make<ValuePolicy>(type, c);
  }

  double act(double time, double s) {
    Observation obs;
    obs.v = vec({s});
    Action a;
    policy->act(time, obs, &a);
    return a.v[0];
  }
};

TEST(BoundedQPolicy, MovesAtMostBoundPerStepAndIsFreeAtEpisodeStart) {
  Configuration extra;
  extra.set("bound", vec({1}));
  Fixture f("mapping/policy/value/q/bounded", "5", extra);
  f.q.f_ = [](const Vector& sa) { return sa[1]; };  // prefers the largest action
  EXPECT_DOUBLE_EQ(f.act(0, 0), 2);
  f.q.f_ = [](const Vector& sa) { return -sa[1]; };  // now the smallest, reachable one step at a time
  EXPECT_DOUBLE_EQ(f.act(1, 0), 1);
  EXPECT_DOUBLE_EQ(f.act(2, 0), 0);
  EXPECT_DOUBLE_EQ(f.act(3, 0), -1);
  EXPECT_DOUBLE_EQ(f.act(4, 0), -2);
  EXPECT_DOUBLE_EQ(f.act(5, 0), -2);
  f.q.f_ = [](const Vector& sa) { return sa[1]; };
  EXPECT_DOUBLE_EQ(f.act(0, 0), 2);  // a new episode: unconstrained
}

TEST(BoundedQPolicy, DistributionIsZeroOutsideTheBound) {
  Configuration extra;
  extra.set("bound", vec({1}));
  Fixture f("mapping/policy/value/q/bounded", "5", extra);
  f.q.f_ = [](const Vector& sa) { return -sa[1]; };
  f.act(0, 0);  // -2
  f.q.f_ = [](const Vector& sa) { return sa[1]; };
  Observation obs;
  obs.v = vec({0});
  Vector d;
  f.policy->distribution(obs, &d);
  EXPECT_EQ(d, vec({0, 1, 0, 0, 0}));  // greedy within {-2, -1}
}

TEST(UcbQPolicy, VisitsUnvisitedActionsFirstThenFollowsUcb1) {
  Configuration extra;
  extra.set("uc_p", 2.0);
  Fixture f("mapping/policy/value/q/ucb", "3", extra);  // actions -2, 0, 2
  f.q.f_ = [](const Vector& sa) { return sa[1] == -2 ? 1.0 : 0.0; };
  std::set<double> first;
  for (int k = 0; k < 3; ++k) first.insert(f.act(k, 0));
  EXPECT_EQ(first, (std::set<double>{-2, 0, 2}));  // each once
  // Independent UCB1: counts n, total N; score = Q + 2 sqrt(ln N / n).
  std::vector<double> n = {1, 1, 1}, q = {1, 0, 0}, actions = {-2, 0, 2};
  for (int k = 3; k < 40; ++k) {
    double total = n[0] + n[1] + n[2], best = -kInf;
    std::vector<double> score(3);
    for (int j = 0; j < 3; ++j) {
      score[j] = q[j] + 2 * std::sqrt(std::log(total) / n[j]);
      best = std::max(best, score[j]);
    }
    const double a = f.act(k, 0);
    const int j = a == -2 ? 0 : a == 0 ? 1 : 2;
    EXPECT_EQ(score[j], best) << "step " << k;
    n[j] += 1;
  }
  EXPECT_GT(n[0], n[1]);  // the better action is chosen most
  EXPECT_GT(n[1], 1);     // but the others are still explored
}

}  // namespace
}  // namespace grl
