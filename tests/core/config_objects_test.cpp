// Objects by `type:`, nesting, parameter kinds, lists of objects and vector syntax.
#include <gtest/gtest.h>

#include "core/probe.h"
#include "grl/environments/environment.h"
#include "support/test_util.h"

namespace grl::testing {

GRL_REGISTER_TYPE(Probe, "testing/probe", "Test-only object with one parameter of every kind");
GRL_REGISTER_TYPE(Provider, "testing/provider", "Test-only object providing vector.action_min");

namespace {

Vector vec(std::initializer_list<double> xs) {
  Vector v(static_cast<Eigen::Index>(xs.size()));
  Eigen::Index i = 0;
  for (double x : xs) v[i++] = x;
  return v;
}

constexpr const char* kEnvironment = R"(
env:
  type: environment/modeled
  model:
    type: model/dynamical
    control_step: 0.03
    dynamics:
      type: dynamics/pendulum
  task:
    type: task/pendulum/swingup
    timeout: 1.5
)";

TEST(ConfigObjects, TypeKeyBuildsTheRegisteredTypeAtEveryLevel) {
  auto tree = build(kEnvironment);
  ASSERT_NE(tree->find("env"), nullptr);
  EXPECT_EQ(tree->find("env")->type_name(), "environment/modeled");
  EXPECT_NE(tree->get<Environment>("env"), nullptr);
  EXPECT_EQ(tree->find("env/model")->type_name(), "model/dynamical");
  EXPECT_EQ(tree->find("env/model/dynamics")->type_name(), "dynamics/pendulum");
  EXPECT_EQ(tree->find("env/task")->type_name(), "task/pendulum/swingup");
  // Paths of nested objects follow the YAML nesting.
  EXPECT_EQ(tree->find("env/model/dynamics")->path(), "env/model/dynamics");
  // The owner receives the nested object itself as its parameter.
  const Value* dynamics = tree->find("env/model")->configuration().find("dynamics");
  ASSERT_NE(dynamics, nullptr);
  EXPECT_EQ(std::get<Configurable*>(*dynamics), tree->find("env/model/dynamics"));
  // Given values and defaults.
  EXPECT_EQ(tree->find("env/model")->configuration().get<double>("control_step"), 0.03);
  EXPECT_EQ(tree->find("env/model")->configuration().get<int>("integration_steps"), 5);
  EXPECT_EQ(tree->find("env/task")->configuration().get<double>("timeout"), 1.5);
}

TEST(ConfigObjects, EveryParameterKindIsConvertedAndDefaulted) {
  auto tree = build(R"(
p:
  type: testing/probe
  count: 3
  offset: -2.5
  values: [1, 2.5, -3]
  mode: slow
  label: hello world
  generator:
    type: random_generator/normal
    sigma: 2
)");
  auto* p = tree->get<Probe>("p");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->count, 3);
  EXPECT_EQ(p->ratio, 0.5);  // default
  EXPECT_EQ(p->offset, -2.5);
  EXPECT_EQ(p->values, vec({1, 2.5, -3}));
  EXPECT_EQ(p->mode, "slow");
  EXPECT_EQ(p->label, "hello world");
  ASSERT_NE(p->generator, nullptr);
  EXPECT_EQ(p->generator->type_name(), "random_generator/normal");
  EXPECT_EQ(p->generator->configuration().get<double>("sigma"), 2.0);
  EXPECT_TRUE(p->parts.empty());
  // The provided value is published in the tree.
  const Value* total = tree->value("p/total");
  ASSERT_NE(total, nullptr);
  EXPECT_EQ(std::get<int64_t>(*total), 3);
}

TEST(ConfigObjects, ListOfObjectsBuildsEachElementInOrder) {
  auto tree = build(R"(
p:
  type: testing/probe
  count: 1
  parts:
    - type: testing/probe
      count: 2
    - type: testing/probe
      count: 3
      parts:
        - type: testing/probe
          count: 4
)");
  auto* p = tree->get<Probe>("p");
  ASSERT_NE(p, nullptr);
  ASSERT_EQ(p->parts.size(), 2u);
  EXPECT_EQ(p->parts[0], tree->find("p/parts/0"));
  EXPECT_EQ(p->parts[1], tree->find("p/parts/1"));
  EXPECT_EQ(p->parts[0]->path(), "p/parts/0");
  EXPECT_EQ(p->parts[0]->count, 2);
  EXPECT_EQ(p->parts[1]->count, 3);
  ASSERT_EQ(p->parts[1]->parts.size(), 1u);
  EXPECT_EQ(p->parts[1]->parts[0]->count, 4);
  // total = 1 + 2 + (3 + 4), computed from the parts' own provided values.
  EXPECT_EQ(std::get<int64_t>(*tree->value("p/total")), 10);
}

TEST(ConfigObjects, ListMayMixReferencesAndNewObjects) {
  auto tree = build(R"(
a:
  type: testing/probe
  count: 5
p:
  type: testing/probe
  parts: [a, {type: testing/probe, count: 2}]
)");
  auto* p = tree->get<Probe>("p");
  ASSERT_EQ(p->parts.size(), 2u);
  EXPECT_EQ(p->parts[0], tree->find("a"));  // the same instance, not a copy
  EXPECT_EQ(p->parts[1], tree->find("p/parts/1"));
  EXPECT_EQ(std::get<int64_t>(*tree->value("p/total")), 1 + 5 + 2);
}

TEST(ConfigObjects, ListElementOfTheWrongTypeIsAnError) {
  const std::string e = build_error(R"(
p:
  type: testing/probe
  parts:
    - type: testing/probe
    - type: random_generator/uniform
)");
  EXPECT_NE(e.find("test.yaml:6:"), std::string::npos) << e;
  EXPECT_NE(e.find("p/parts/1"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a type starting with 'testing/probe'"), std::string::npos) << e;
  EXPECT_NE(e.find("found 'random_generator/uniform'"), std::string::npos) << e;
}

TEST(ConfigObjects, SingleObjectGivenForAListIsAnError) {
  const std::string e = build_error("p: {type: testing/probe, parts: {type: testing/probe}}");
  EXPECT_NE(e.find("p/parts"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a list of objects of type testing/probe, found a single object"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("write it as a list"), std::string::npos) << e;
}

TEST(ConfigObjects, VectorSyntaxes) {
  auto tree = build(R"(
flow: {type: testing/probe, values: [1, 2]}
bare: {type: testing/probe, values: 3}
quoted: {type: testing/probe, values: "[1, 2]"}
empty: {type: testing/probe, values: []}
block:
  type: testing/probe
  values:
    - 4
    - -5.5
computed: {type: testing/probe, values: [1+1, 2*3, -1]}
)");
  EXPECT_EQ(tree->get<Probe>("flow")->values, vec({1, 2}));
  EXPECT_EQ(tree->get<Probe>("bare")->values, vec({3}));
  EXPECT_EQ(tree->get<Probe>("quoted")->values, vec({1, 2}));
  EXPECT_EQ(tree->get<Probe>("empty")->values.size(), 0);
  EXPECT_EQ(tree->get<Probe>("block")->values, vec({4, -5.5}));
  EXPECT_EQ(tree->get<Probe>("computed")->values, vec({2, 6, -1}));
}

TEST(ConfigObjects, NumbersAcceptIntegralFormsAndRejectFractionsForIntegers) {
  auto tree = build("p: {type: testing/probe, count: 4.0, ratio: 1e-1, offset: .inf}");
  EXPECT_EQ(tree->get<Probe>("p")->count, 4);
  EXPECT_EQ(tree->get<Probe>("p")->ratio, 0.1);
  EXPECT_EQ(tree->get<Probe>("p")->offset, kInf);
  const std::string e = build_error("p: {type: testing/probe, count: 2.5}");
  EXPECT_NE(e.find("p/count: expected an integer, found 2.5"), std::string::npos) << e;
}

TEST(ConfigObjects, PlainSectionsAreNamespacesOfObjectsAndValues) {
  auto tree = build(R"(
group:
  first: {type: testing/probe, count: 2}
  number: 7
  words: some text
)");
  EXPECT_EQ(tree->find("group"), nullptr);  // a section is not an object
  ASSERT_NE(tree->get<Probe>("group/first"), nullptr);
  EXPECT_EQ(tree->get<Probe>("group/first")->path(), "group/first");
  EXPECT_EQ(std::get<double>(*tree->value("group/number")), 7.0);
  EXPECT_EQ(std::get<std::string>(*tree->value("group/words")), "some text");
}

TEST(ConfigObjects, StringOptionsAreChecked) {
  const std::string e = build_error("p: {type: testing/probe, mode: slwo}");
  EXPECT_NE(e.find("test.yaml:1:"), std::string::npos) << e;
  EXPECT_NE(e.find("p/mode"), std::string::npos) << e;
  EXPECT_NE(e.find("expected one of {fast, slow}, found 'slwo'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'slow'?"), std::string::npos) << e;
}

}  // namespace
}  // namespace grl::testing
