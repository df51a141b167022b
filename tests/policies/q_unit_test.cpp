// mapping/policy/value/q (algorithm facts B.6): Q(s, a) read for every discretized action, the
// sampler picks one.
#include <gtest/gtest.h>

#include <cmath>

#include "grl/policies/policy.h"
#include "grl/projectors/projector.h"
#include "grl/representations/representation.h"
#include "support/test_util.h"

namespace grl {
namespace {

// Input [s, a] with s in {0, 1}, a in {-3, 0, 3} -> the single feature 3 s + (a + 3) / 3.
class QTableProjector : public Projector {
 public:
  void project(const Vector& in, Projection* out) const override {
    out->set_index(1);
    out->indices[0] = std::lround(in[0]) * 3 + std::lround((in[1] + 3) / 3);
  }
  size_t memory() const override { return 6; }
};
GRL_REGISTER_TYPE(QTableProjector, "projector/comp_test_q_table", "Test-only one-hot (s, a) table");

std::unique_ptr<ConfigTree> q_policy(const std::string& sampler, uint64_t seed = 1) {
  return testing::build(
      "d: {type: discretizer/uniform, min: [-3], max: [3], steps: [3]}\n"
      "p: {type: projector/comp_test_q_table}\n"
      "r: {type: representation/parameterized/linear, memory: 6}\n"
      "policy:\n"
      "  type: mapping/policy/value/q\n"
      "  discretizer: d\n"
      "  projector: p\n"
      "  representation: r\n"
      "  sampler: " +
          sampler + "\n",
      seed);
}

// Q(0, .) = [1, 5, 2], Q(1, .) = [7, 7, 0].
ValuePolicy* with_q(const ConfigTree& tree) {
  Vector q(6);
  q << 1, 5, 2, 7, 7, 0;
  tree.get<ParameterizedRepresentation>("r")->set_params(q);
  return tree.get<ValuePolicy>("policy");
}

Observation state(double s) {
  Observation o;
  o.v = Vector::Constant(1, s);
  return o;
}

TEST(QPolicy, GreedyPicksTheArgmaxAction) {
  auto tree = q_policy("{type: sampler/greedy}");
  ValuePolicy* policy = with_q(*tree);
  ASSERT_NE(policy, nullptr);
  Vector values;
  policy->values(state(0), &values);
  Vector expected(3);
  expected << 1, 5, 2;
  EXPECT_EQ(values, expected);
  for (int k = 0; k < 20; ++k) {
    Action a;
    policy->act(k == 0 ? 0.0 : 1.0, state(0), &a);
    ASSERT_EQ(a.v.size(), 1);
    EXPECT_DOUBLE_EQ(a.v[0], 0.0);  // the middle voltage has Q = 5
    EXPECT_EQ(a.type, ActionType::kGreedy);
  }
  EXPECT_EQ(policy->actions(state(0)).size(), 3u);
  EXPECT_DOUBLE_EQ(policy->actions(state(0))[2][0], 3.0);
}

TEST(QPolicy, TiesAndDistribution) {
  auto tree = q_policy("{type: sampler/greedy}");
  ValuePolicy* policy = with_q(*tree);
  Vector dist;
  policy->distribution(state(1), &dist);
  Vector expected(3);
  expected << 0.5, 0.5, 0;
  EXPECT_TRUE(dist.isApprox(expected, 1e-12)) << dist.transpose();
  int minus = 0, zero = 0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    Action a;
    policy->act(1.0, state(1), &a);
    minus += a.v[0] == -3.0;
    zero += a.v[0] == 0.0;
  }
  EXPECT_EQ(minus + zero, n);
  EXPECT_NEAR(minus / double(n), 0.5, 5 * std::sqrt(0.25 / n));
  // Expected value under the policy: 0.5 * 7 + 0.5 * 7.
  EXPECT_NEAR(policy->value(state(1)), 7.0, 1e-12);
}

TEST(QPolicy, EpsilonGreedyDistributionAndFrequencies) {
  auto tree = q_policy("{type: sampler/epsilon_greedy, epsilon: 0.3}");
  ValuePolicy* policy = with_q(*tree);
  Vector dist;
  policy->distribution(state(0), &dist);
  Vector expected(3);
  expected << 0.1, 0.8, 0.1;
  EXPECT_TRUE(dist.isApprox(expected, 1e-12)) << dist.transpose();
  EXPECT_NEAR(policy->value(state(0)), 0.1 * 1 + 0.8 * 5 + 0.1 * 2, 1e-12);
  const int n = 20000;
  Vector freq = Vector::Zero(3);
  for (int k = 0; k < n; ++k) {
    Action a;
    policy->act(1.0, state(0), &a);
    freq[std::lround((a.v[0] + 3) / 3)] += 1.0 / n;
  }
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(freq[i], expected[i], 5 * std::sqrt(expected[i] * (1 - expected[i]) / n)) << i;
}

// A Q policy of `type` over the pendulum's tile coding (collision detection `safe`) and a linear
// representation, with a greedy sampler; `more` adds policy parameters.
std::unique_ptr<ConfigTree> tile_coded_q(const std::string& type, const std::string& safe = "0",
                                         const std::string& more = "") {
  return testing::build(
      "d: {type: discretizer/uniform, min: [-3], max: [3], steps: [3]}\n"
      "p: {type: projector/tile_coding, tilings: 16, memory: 8388608, safe: " + safe +
      ", resolution: [0.31415, 3.1415, 3], wrapping: [6.283, 0, 0]}\n"
      "r: {type: representation/parameterized/linear, memory: 8388608}\n"
      "policy: {type: " + type + ", discretizer: d, projector: p, representation: r, "
      "sampler: {type: sampler/greedy}" + more + "}\n");
}

Observation pendulum_state() {
  Observation obs;
  obs.v = Vector(2);
  obs.v << 1.0, -2.0;
  return obs;
}

TEST(QPolicy, ReadsTheRealTileCodedRepresentation) {
  // With tile coding and a linear representation the policy's values are the representation's
  // reads of [observation, action] for each action.
  auto tree = tile_coded_q("mapping/policy/value/q");
  auto* policy = tree->get<ValuePolicy>("policy");
  auto* p = tree->get<Projector>("p");
  auto* r = tree->get<Representation>("r");
  const Observation obs = pendulum_state();
  Vector values;
  policy->values(obs, &values);
  ASSERT_EQ(values.size(), 3);
  for (int k = 0; k < 3; ++k) {
    Vector in(3);
    in << 1.0, -2.0, -3.0 + 3 * k;
    Projection proj;
    p->project(in, &proj);
    EXPECT_DOUBLE_EQ(values[k], r->value(proj));
  }
  Eigen::Index best;
  values.maxCoeff(&best);
  Action a;
  policy->act(0.0, obs, &a);
  EXPECT_DOUBLE_EQ(a.v[0], -3.0 + 3 * static_cast<double>(best));
}

// After act(), chosen_read() hands out the chosen action's Q value with the projector,
// representation and version it was read with, for the predictor to reuse (Transition::
// ValueRead); only when the projector is pure (tile coding without collision detection), for
// both the plain and the bounded Q policy.
TEST(QPolicy, HandsOutTheChosenActionsReadOnlyForAPureProjector) {
  for (const char* type : {"mapping/policy/value/q", "mapping/policy/value/q/bounded"}) {
    for (const char* safe : {"0", "1"}) {
      auto tree = tile_coded_q(type, safe, std::string(type).find("bounded") != std::string::npos ? ", bound: [6]" : "");
      auto* policy = tree->get<ValuePolicy>("policy");
      auto* p = tree->get<Projector>("p");
      auto* r = tree->get<Representation>("r");
      const Observation obs = pendulum_state();
      Action a;
      policy->act(0.0, obs, &a);
      Transition::ValueRead read;
      read.version = 12345;
      policy->chosen_read(&read);
      const std::string what = std::string(type) + " safe " + safe;
      if (std::string(safe) == "1") {
        EXPECT_EQ(read.version, 0u) << what;
        EXPECT_EQ(read.projector, nullptr) << what;
        continue;
      }
      EXPECT_EQ(read.projector, p) << what;
      EXPECT_EQ(read.representation, r) << what;
      EXPECT_EQ(read.version, r->version()) << what;
      Vector in(3);
      in << 1.0, -2.0, a.v[0];
      Projection proj;
      p->project(in, &proj);
      EXPECT_EQ(read.value, r->value(proj)) << what;
      Vector values;
      policy->values(obs, &values);
      EXPECT_EQ(read.value, values.maxCoeff()) << what << ": the greedy sampler's choice";
    }
  }
}

}  // namespace
}  // namespace grl
