// Arithmetic in configuration values: precedence, ++ concatenation, -- ranges, ** replication,
// parentheses, broadcasting and the deprecated '+' concatenation of older files.
#include <gtest/gtest.h>

#include "core/probe.h"
#include "support/test_util.h"

namespace grl::testing {
namespace {

Vector vec(std::initializer_list<double> xs) {
  Vector v(static_cast<Eigen::Index>(xs.size()));
  Eigen::Index i = 0;
  for (double x : xs) v[i++] = x;
  return v;
}

Vector values_of(const std::string& expression) {
  auto tree = build("p: {type: testing/probe, values: \"" + expression + "\"}");
  return tree->get<Probe>("p")->values;
}

double offset_of(const std::string& expression) {
  auto tree = build("p: {type: testing/probe, offset: \"" + expression + "\"}");
  return tree->get<Probe>("p")->offset;
}

TEST(ConfigExpressions, MultiplicationBindsTighterThanAdditionAndParenthesesGroup) {
  EXPECT_EQ(offset_of("1 + 2 * 3"), 7);
  EXPECT_EQ(offset_of("(1 + 2) * 3"), 9);
  EXPECT_EQ(offset_of("10 - 2 - 3"), 5);  // left-associative
  EXPECT_EQ(offset_of("2 * 3 - 1 * 4"), 2);
  EXPECT_EQ(offset_of("-1"), -1);
  EXPECT_EQ(offset_of("0-1"), -1);
  EXPECT_EQ(offset_of("-(2 + 3) * 2"), -10);
  EXPECT_EQ(offset_of("1.5e-1 + 1"), 1.15);
}

TEST(ConfigExpressions, VectorOperatorsBroadcastScalars) {
  EXPECT_EQ(values_of("[1, 2] + 1"), vec({2, 3}));
  EXPECT_EQ(values_of("2 * [1, 2, 3]"), vec({2, 4, 6}));
  EXPECT_EQ(values_of("[1, 2] * [3, 4]"), vec({3, 8}));
  EXPECT_EQ(values_of("[5, 5] - [1, 2]"), vec({4, 3}));
  EXPECT_EQ(values_of("[1, 2] + [10, 20] * 2"), vec({21, 42}));
}

TEST(ConfigExpressions, ConcatenationRangeAndReplication) {
  EXPECT_EQ(values_of("[1, 2] ++ [3]"), vec({1, 2, 3}));
  EXPECT_EQ(values_of("1 ++ 2 ++ [3, 4]"), vec({1, 2, 3, 4}));
  EXPECT_EQ(values_of("0 -- 4"), vec({0, 1, 2, 3}));
  EXPECT_EQ(values_of("2 -- 2").size(), 0);
  EXPECT_EQ(values_of("[1, 0] ** 3"), vec({1, 0, 1, 0, 1, 0}));
  EXPECT_EQ(values_of("[0] ** 2 ++ [1]"), vec({0, 0, 1}));
  EXPECT_EQ(values_of("([1, 2] ++ [3]) * 2"), vec({2, 4, 6}));
}

TEST(ConfigExpressions, ReferencesTakePartInExpressions) {
  auto tree = build(R"(
env:
  type: environment/modeled
  model: {type: model/dynamical, dynamics: {type: dynamics/pendulum}}
  task: {type: task/pendulum/swingup}
p:
  type: testing/probe
  count: env/task/observation_dims + env/task/action_dims
  values: env/task/action_min ++ env/task/action_max * 2
  offset: env/model/control_step * 100
)");
  auto* p = tree->get<Probe>("p");
  EXPECT_EQ(p->count, 3);
  EXPECT_EQ(p->values, vec({-3, 6}));
  EXPECT_DOUBLE_EQ(p->offset, 5);
}

TEST(ConfigExpressions, PlusBetweenVectorsOfDifferentLengthsConcatenatesWithAWarning) {
  auto tree = build(R"(
vars:
  lo: [1, 2]
p:
  type: testing/probe
  values: vars/lo + [3]
)");
  EXPECT_EQ(tree->get<Probe>("p")->values, vec({1, 2, 3}));
  ASSERT_EQ(tree->warnings().size(), 1u);
  const std::string& w = tree->warnings()[0];
  EXPECT_TRUE(contains(w, "test.yaml:6:")) << w;
  EXPECT_TRUE(contains(w, "p/values")) << w;
  EXPECT_TRUE(contains(w, "write '++'")) << w;

  // Equal lengths add element-wise, without a warning.
  auto same = build("p: {type: testing/probe, values: \"[1, 2] + [3, 4]\"}");
  EXPECT_EQ(same->get<Probe>("p")->values, vec({4, 6}));
  EXPECT_TRUE(same->warnings().empty());
}

TEST(ConfigExpressions, ErrorsNameTheParameter) {
  std::string e = build_error("p: {type: testing/probe, values: \"[1, 2] * [1, 2, 3]\"}");
  EXPECT_TRUE(contains(e, "test.yaml:1:")) << e;
  EXPECT_TRUE(contains(e, "p/values")) << e;
  EXPECT_TRUE(contains(e, "vector size mismatch")) << e;

  e = build_error("p: {type: testing/probe, count: \"[1, 2] + 1\"}");
  EXPECT_TRUE(contains(e, "p/count: expected an integer, found the vector [2, 3]")) << e;

  e = build_error("p: {type: testing/probe, values: \"1.5 -- 3\"}");
  EXPECT_TRUE(contains(e, "p/values")) << e;
  EXPECT_TRUE(contains(e, "'--' needs two integers")) << e;

  e = build_error("p: {type: testing/probe, offset: \"2 * (1 + 3\"}");
  EXPECT_TRUE(contains(e, "p/offset: expected a number, found '2 * (1 + 3'")) << e;
}

}  // namespace
}  // namespace grl::testing
