// The built configuration written back as YAML: references as paths, everything else resolved;
// reloading the dump rebuilds the same configuration.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/probe.h"
#include "support/test_util.h"

namespace grl::testing {
namespace {

std::string dump_of_text(const std::string& yaml) {
  // The dump carries its seed: no seed from the "command line" here.
  ConfigTree tree;
  tree.load_string(yaml, "dump.yaml");
  tree.instantiate();
  return tree.dump();
}

void expect_dump_is_a_fixed_point(const std::string& first, const std::string& what) {
  const std::string second = dump_of_text(first);
  EXPECT_EQ(second, first) << what << ": reloading the dump changed it";
  EXPECT_EQ(dump_of_text(second), second) << what;
}

TEST(ConfigDump, SampleConfigurationsReloadAndRebuildIdentically) {
  const std::filesystem::path dir = source_path("cfg/pendulum");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    SCOPED_TRACE(entry.path().string());
    ConfigTree::Options options;
    options.seed = 3;
    options.seed_given = true;
    ConfigTree tree(options);
    tree.load_file(entry.path().string());
    tree.instantiate();
    const std::string dump = tree.dump();
    EXPECT_TRUE(contains(dump, "seed: 3")) << dump;
    EXPECT_TRUE(contains(dump, "experiment:")) << dump;
    expect_dump_is_a_fixed_point(dump, entry.path().filename().string());
  }
  EXPECT_GE(files, 1);
}

TEST(ConfigDump, ReferenceExperimentKeepsItsReferencesAsPaths) {
  ConfigTree tree;
  tree.load_file(source_path("cfg/pendulum/sarsa_tc.yaml"));
  tree.instantiate();
  const std::string dump = tree.dump();
  EXPECT_TRUE(contains(dump, "projector: experiment/agent/policy/projector")) << dump;
  EXPECT_TRUE(contains(dump, "representation: experiment/agent/policy/representation")) << dump;
  // A reference to a value is written as the value.
  EXPECT_TRUE(contains(dump, "memory: 8388608")) << dump;
  EXPECT_FALSE(contains(dump, "memory: experiment")) << dump;
  // System parameters filled from the task, written explicitly.
  EXPECT_TRUE(contains(dump, "min: [-3]")) << dump;
}

TEST(ConfigDump, ProbeTreeRoundTrips) {
  const std::string yaml = R"(
vars: {n: 2, lo: [-1, -2], name: text}
env:
  type: environment/modeled
  model: {type: model/dynamical, dynamics: {type: dynamics/pendulum}}
  task: {type: task/pendulum/swingup}
shared: {type: random_generator/uniform, upper: 4}
a: {type: testing/probe, count: 4}
p:
  type: testing/probe
  count: vars/n + 1
  values: env/task/observation_dims ++ vars/lo
  label: vars/name
  generator: shared
  parts: [a, {type: testing/probe, generator: ../../../../shared}]
)";
  const std::string dump = dump_of_text(yaml);
  // Objects referenced by path are written as their absolute path, computed values as values.
  EXPECT_TRUE(contains(dump, "generator: shared")) << dump;
  EXPECT_TRUE(contains(dump, "count: 3")) << dump;
  EXPECT_TRUE(contains(dump, "values: [2, -1, -2]")) << dump;
  EXPECT_TRUE(contains(dump, "label: text")) << dump;
  EXPECT_TRUE(contains(dump, "- a\n")) << dump;
  // Defaults and system values are written too; provided values are not.
  EXPECT_TRUE(contains(dump, "ratio: 0.5")) << dump;
  EXPECT_TRUE(contains(dump, "limits: [-3]")) << dump;
  EXPECT_FALSE(contains(dump, "total")) << dump;
  EXPECT_FALSE(contains(dump, "observation_max")) << dump;
  expect_dump_is_a_fixed_point(dump, "probe tree");

  // The reloaded tree has the same shared instances.
  ConfigTree again;
  again.load_string(dump, "dump.yaml");
  again.instantiate();
  auto* p = again.get<Probe>("p");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->generator, again.find("shared"));
  ASSERT_EQ(p->parts.size(), 2u);
  EXPECT_EQ(p->parts[0], again.find("a"));
  EXPECT_EQ(p->parts[1]->generator, again.find("shared"));
}

TEST(ConfigDump, SourceIsTheMergedYamlBeforeInstantiation) {
  ConfigTree tree;
  tree.load_string("p: {type: testing/probe, count: 2}", "a.yaml");
  tree.override_value("p/count", "5");
  const std::string source = tree.source();
  EXPECT_TRUE(contains(source, "count: 5")) << source;
  EXPECT_FALSE(contains(source, "ratio")) << source;
}

}  // namespace
}  // namespace grl::testing
