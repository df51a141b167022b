// References by path: absolute and relative paths share the instance; provided values; errors
// for references that resolve to nothing, to the wrong type, forward references and cycles.
#include <gtest/gtest.h>

#include <cmath>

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

// The agent of cfg/pendulum/sarsa_tc.yaml, with both reference styles.
constexpr const char* kAgent = R"(
experiment:
  environment:
    type: environment/modeled
    model: {type: model/dynamical, dynamics: {type: dynamics/pendulum}}
    task: {type: task/pendulum/swingup}
  agent:
    type: agent/td
    policy:
      type: mapping/policy/value/q
      discretizer:
        type: discretizer/uniform
        min: experiment/environment/task/action_min
        max: /experiment/environment/task/action_max
        steps: [3]
      projector:
        type: projector/tile_coding
        tilings: 4
        memory: 1024
        resolution: [0.31415, 3.1415, 3]
      representation:
        type: representation/parameterized/linear
        memory: ../../projector/memory
      sampler: {type: sampler/greedy}
    predictor:
      type: predictor/sarsa
      projector: experiment/agent/policy/projector
      representation: ../../policy/representation
      trace: {type: trace/enumerated/replacing}
)";

TEST(ConfigReferences, AbsoluteAndRelativePathsShareTheInstance) {
  auto tree = build(kAgent);
  Configurable* projector = tree->find("experiment/agent/policy/projector");
  Configurable* representation = tree->find("experiment/agent/policy/representation");
  ASSERT_NE(projector, nullptr);
  ASSERT_NE(representation, nullptr);
  const Configuration& predictor = tree->find("experiment/agent/predictor")->configuration();
  // Absolute path.
  EXPECT_EQ(std::get<Configurable*>(*predictor.find("projector")), projector);
  // Relative path: '..' is the object owning the parameter, '../..' its owner.
  EXPECT_EQ(std::get<Configurable*>(*predictor.find("representation")), representation);
  // Looking up through the reference reaches the same object.
  EXPECT_EQ(tree->find("experiment/agent/predictor/projector"), projector);
  EXPECT_EQ(tree->find("experiment/agent/predictor/representation"), representation);
}

TEST(ConfigReferences, ReferencesToValuesCopyTheResolvedValue) {
  auto tree = build(kAgent);
  // memory: ../../projector/memory
  EXPECT_EQ(
      tree->find("experiment/agent/policy/representation")->configuration().get<int>("memory"),
      1024);
  // Provided values of the task, by absolute path with and without a leading '/'.
  const Configuration& d = tree->find("experiment/agent/policy/discretizer")->configuration();
  EXPECT_EQ(d.get<Vector>("min"), vec({-3}));
  EXPECT_EQ(d.get<Vector>("max"), vec({3}));
}

TEST(ConfigReferences, ProvidedValuesCanBeReferencedAndComputedWith) {
  auto tree = build(R"(
env:
  type: environment/modeled
  model: {type: model/dynamical, dynamics: {type: dynamics/pendulum}}
  task: {type: task/pendulum/swingup}
max: {type: testing/probe, values: env/task/observation_max}
relative: {type: testing/probe, values: ../../env/task/observation_min}
dims: {type: testing/probe, count: env/task/observation_dims+1}
state_action: {type: testing/probe, values: env/task/observation_max ++ env/task/action_max}
)");
  EXPECT_EQ(tree->get<Probe>("max")->values, vec({2 * M_PI, 12 * M_PI}));
  EXPECT_EQ(tree->get<Probe>("relative")->values, vec({0, -12 * M_PI}));
  EXPECT_EQ(tree->get<Probe>("dims")->count, 3);
  EXPECT_EQ(tree->get<Probe>("state_action")->values, vec({2 * M_PI, 12 * M_PI, 3}));
}

TEST(ConfigReferences, PathsTraverseReferences) {
  auto tree = build(kAgent + std::string(R"(
probe:
  type: testing/probe
  count: experiment/agent/predictor/projector/tilings
)"));
  // 'predictor/projector' is itself a reference to policy/projector.
  EXPECT_EQ(tree->get<Probe>("probe")->count, 4);
}

TEST(ConfigReferences, TopLevelSectionsHoldVariablesForLaterUse) {
  auto tree = build(R"(
vars:
  n: 3
  lo: [-1, -2]
  name: run
a: {type: testing/probe, count: vars/n * 2, values: "vars/lo ++ [5]", label: vars/name}
b: {type: testing/probe, generator: {type: random_generator/uniform}}
c: {type: testing/probe, generator: b/generator}
)");
  EXPECT_EQ(tree->get<Probe>("a")->count, 6);
  EXPECT_EQ(tree->get<Probe>("a")->values, vec({-1, -2, 5}));
  EXPECT_EQ(tree->get<Probe>("a")->label, "run");
  EXPECT_EQ(tree->get<Probe>("c")->generator, tree->get<Probe>("b")->generator);
}

TEST(ConfigReferences, ReferenceToNothingNamesThePathAndSuggestsOne) {
  std::string e = build_error(kAgent + std::string(R"(
probe: {type: testing/probe, values: experiment/environment/task/action_mx}
)"));
  EXPECT_TRUE(contains(e, "test.yaml:")) << e;
  EXPECT_TRUE(contains(e, "probe/values")) << e;
  EXPECT_TRUE(contains(e, "reference 'experiment/environment/task/action_mx' resolves to nothing"))
      << e;
  EXPECT_TRUE(contains(e, "did you mean 'experiment/environment/task/action_max'?")) << e;

  // A misspelled object in the middle of the path, where an object is expected.
  e = build_error(kAgent + std::string(R"(
probe: {type: testing/probe, generator: experiment/agnet/policy/sampler}
)"));
  EXPECT_TRUE(contains(e, "probe/generator")) << e;
  EXPECT_TRUE(contains(e, "'experiment/agnet/policy/sampler'")) << e;
  EXPECT_TRUE(contains(e, "neither a known path nor an object")) << e;
  EXPECT_TRUE(contains(e, "did you mean 'experiment/agent/policy/sampler'?")) << e;

  // A relative path gets a relative suggestion.
  e = build_error(R"(
p:
  type: testing/probe
  count: 2
  parts:
    - {type: testing/probe, count: ../../../cuont}
)");
  EXPECT_TRUE(contains(e, "test.yaml:6:")) << e;
  EXPECT_TRUE(contains(e, "p/parts/0/count")) << e;
  EXPECT_TRUE(contains(e, "did you mean '../../../count'?")) << e;
}

TEST(ConfigReferences, ReferenceToAnObjectOfTheWrongTypeIsAnError) {
  const std::string e = build_error(R"(
env:
  type: environment/modeled
  model: {type: model/dynamical, dynamics: {type: dynamics/pendulum}}
  task: env/model
)");
  EXPECT_TRUE(contains(e, "test.yaml:5:")) << e;
  EXPECT_TRUE(contains(e, "env/task")) << e;
  EXPECT_TRUE(contains(e, "expected an object of type task")) << e;
  EXPECT_TRUE(contains(e, "found 'env/model' of type model/dynamical")) << e;
}

TEST(ConfigReferences, ObjectWhereAVectorIsExpectedIsAnError) {
  const std::string e = build_error(kAgent + std::string(R"(
probe: {type: testing/probe, values: experiment/environment/task}
)"));
  EXPECT_TRUE(contains(e, "probe/values")) << e;
  EXPECT_TRUE(contains(e, "expected a vector")) << e;
  EXPECT_TRUE(contains(e, "task/pendulum/swingup")) << e;
}

TEST(ConfigReferences, ForwardReferenceIsAnErrorNamingTheLine) {
  const std::string e = build_error(R"(
a: {type: testing/probe, generator: b/generator}
b:
  type: testing/probe
  generator: {type: random_generator/uniform}
)");
  EXPECT_TRUE(contains(e, "test.yaml:2:")) << e;
  EXPECT_TRUE(contains(e, "a/generator")) << e;
  EXPECT_TRUE(contains(e, "'b/generator'")) << e;
  EXPECT_TRUE(contains(e, "defined later (line 5)")) << e;
}

TEST(ConfigReferences, PlainParametersOfTheObjectsBeingBuiltMayBeReferencedBeforeTheirLine) {
  auto tree = build(R"(
p:
  type: testing/probe
  values: ../limits * 2
  parts:
    - {type: testing/probe, count: ../../../count + 1}
  count: 3
  limits: [1, 2]
)");
  EXPECT_EQ(tree->get<Probe>("p")->values, vec({2, 4}));
  EXPECT_EQ(tree->get<Probe>("p")->parts[0]->count, 4);
  // A later object is still a forward reference.
  const std::string e = build_error(R"(
p:
  type: testing/probe
  parts: [q]
q: {type: testing/probe}
)");
  EXPECT_TRUE(contains(e, "p/parts")) << e;
  EXPECT_TRUE(contains(e, "defined later (line 5)")) << e;
}

TEST(ConfigReferences, CycleIsAnError) {
  const std::string e = build_error(R"(
p:
  type: testing/probe
  parts: [p]
)");
  EXPECT_TRUE(contains(e, "test.yaml:4:")) << e;
  EXPECT_TRUE(contains(e, "p/parts")) << e;
  EXPECT_TRUE(contains(e, "cycle")) << e;

  const std::string v = build_error(R"(
vars:
  a: vars/b + 1
  b: vars/a + 1
p: {type: testing/probe, count: vars/a}
)");
  EXPECT_TRUE(contains(v, "vars/")) << v;
  EXPECT_TRUE(contains(v, "cycle")) << v;
}

TEST(ConfigReferences, NoneIsAcceptedForOptionalObjectsOnly) {
  auto tree =
      build("p: {type: testing/probe, generator: 0}\nq: {type: testing/probe, generator: none}");
  EXPECT_EQ(tree->get<Probe>("p")->generator, nullptr);
  EXPECT_EQ(tree->get<Probe>("q")->generator, nullptr);
  const std::string e = build_error(R"(
env:
  type: environment/modeled
  model: {type: model/dynamical, dynamics: {type: dynamics/pendulum}}
  task: 0
)");
  EXPECT_TRUE(contains(e, "env/task")) << e;
  EXPECT_TRUE(contains(e, "task")) << e;
  EXPECT_TRUE(contains(e, "required")) << e;
}

}  // namespace
}  // namespace grl::testing
