// System parameters (manual 7.2): a parameter with a role that a file leaves out takes the value
// provided under that role, when exactly one value is provided.
#include <gtest/gtest.h>

#include <cmath>

#include "core/probe.h"
#include "support/test_util.h"

namespace grl::testing {
namespace {

constexpr const char* kEnvironment = R"(
env:
  type: environment/modeled
  model: {type: model/dynamical, dynamics: {type: dynamics/pendulum}}
  task: {type: task/pendulum/swingup}
)";

TEST(ConfigSystem, LeftOutSystemParameterTakesTheUniqueProvidedValue) {
  auto tree = build(kEnvironment + std::string(R"(
p: {type: testing/probe}
policy: {type: mapping/policy/random}
disc: {type: discretizer/uniform, steps: [5]}
)"));
  // testing/probe 'limits' has role vector.action_min: the task's action_min is [-3].
  ASSERT_EQ(tree->get<Probe>("p")->limits.size(), 1);
  EXPECT_EQ(tree->get<Probe>("p")->limits[0], -3);
  // The same for the real components (output_min/max, min/max).
  const Configuration& policy = tree->find("policy")->configuration();
  EXPECT_EQ(policy.get<Vector>("output_min")[0], -3);
  EXPECT_EQ(policy.get<Vector>("output_max")[0], 3);
  const Configuration& disc = tree->find("disc")->configuration();
  EXPECT_EQ(disc.get<Vector>("min")[0], -3);
  EXPECT_EQ(disc.get<Vector>("max")[0], 3);
}

TEST(ConfigSystem, TheRoleOfTheRequestingParameterSelectsTheProvidedValue) {
  // The same discretizer type spans the observations where 'discretizer.observation' is
  // requested, and the actions where 'discretizer.action' is (mapping/policy/value/q).
  auto tree = build(kEnvironment + std::string(R"(
p:
  type: testing/probe
  grid: {type: discretizer/uniform, steps: [2, 3]}
)"));
  const Configuration& grid = tree->find("p/grid")->configuration();
  ASSERT_EQ(grid.get<Vector>("min").size(), 2);
  EXPECT_EQ(grid.get<Vector>("min")[1], -12 * M_PI);
  EXPECT_EQ(grid.get<Vector>("max")[0], 2 * M_PI);
  auto q = build(kEnvironment + std::string(R"(
q:
  type: mapping/policy/value/q
  discretizer: {type: discretizer/uniform, steps: [3]}
  projector: {type: projector/tile_coding, tilings: 1, memory: 64, resolution: [1, 1, 1]}
  representation: {type: representation/parameterized/linear, memory: 64}
  sampler: {type: sampler/greedy}
)"));
  const Configuration& actions = q->find("q/discretizer")->configuration();
  ASSERT_EQ(actions.get<Vector>("min").size(), 1);
  EXPECT_EQ(actions.get<Vector>("min")[0], -3);
}

TEST(ConfigSystem, GivenValueWinsOverTheProvidedOne) {
  auto tree = build(kEnvironment + std::string("p: {type: testing/probe, limits: [7, 8]}\n"));
  ASSERT_EQ(tree->get<Probe>("p")->limits.size(), 2);
  EXPECT_EQ(tree->get<Probe>("p")->limits[0], 7);
}

TEST(ConfigSystem, OnlyValuesProvidedEarlierCount) {
  // Nothing is provided before 'p': the default (empty) stays.
  auto tree = build("p: {type: testing/probe}\n" + std::string(kEnvironment));
  EXPECT_EQ(tree->get<Probe>("p")->limits.size(), 0);
}

TEST(ConfigSystem, EqualValuesFromSeveralProvidersAreNotAmbiguous) {
  auto tree = build(R"(
a: {type: testing/provider, min: [-2]}
b: {type: testing/provider, min: [-2]}
p: {type: testing/probe}
)");
  ASSERT_EQ(tree->get<Probe>("p")->limits.size(), 1);
  EXPECT_EQ(tree->get<Probe>("p")->limits[0], -2);
}

TEST(ConfigSystem, DifferentValuesFromSeveralProvidersAreAmbiguous) {
  const std::string e = build_error(R"(
a: {type: testing/provider, min: [-2]}
b: {type: testing/provider, min: [-5, -6]}
p: {type: testing/probe}
)");
  EXPECT_TRUE(contains(e, "test.yaml:4:")) << e;
  EXPECT_TRUE(contains(e, "p: system parameter 'limits' (vector.action_min) is ambiguous")) << e;
  EXPECT_TRUE(contains(e, "a/action_min = [-2]")) << e;
  EXPECT_TRUE(contains(e, "b/action_min = [-5, -6]")) << e;
  EXPECT_TRUE(contains(e, "set it explicitly")) << e;
  // Setting it explicitly resolves the ambiguity.
  auto tree = build(R"(
a: {type: testing/provider, min: [-2]}
b: {type: testing/provider, min: [-5, -6]}
p: {type: testing/probe, limits: b/action_min}
)");
  EXPECT_EQ(tree->get<Probe>("p")->limits.size(), 2);
}

TEST(ConfigSystem, SystemValuesAreWrittenBackExplicitly) {
  auto tree = build(kEnvironment + std::string("p: {type: testing/probe}\n"));
  const std::string dump = tree->dump();
  EXPECT_TRUE(contains(dump, "limits: [-3]")) << dump;
}

}  // namespace
}  // namespace grl::testing
