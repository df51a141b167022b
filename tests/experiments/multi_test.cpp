// experiment/multi: every instance's files equal those of a separate run of the prototype with
// seed + i, whatever the number of threads.
#include <gtest/gtest.h>

#include <sstream>

#include "grl/core/tree.h"
#include "grl/experiments/experiment.h"
#include "support/test_util.h"

namespace grl {
namespace {

// The rows of an online_learning output file without the wall-time column (the 6th).
std::vector<std::vector<std::string>> rows(const std::string& path) {
  std::vector<std::vector<std::string>> out;
  std::istringstream in(testing::read_file(path));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::vector<std::string> row;
    int column = 0;
    for (std::string w; words >> w; ++column)
      if (column != 5) row.push_back(w);
    out.push_back(row);
  }
  return out;
}

std::unique_ptr<ConfigTree> tree_from(const std::string& source, bool is_file, uint64_t seed,
                                      const std::vector<std::pair<std::string, std::string>>& overrides) {
  ConfigTree::Options options;
  options.seed = seed;
  options.seed_given = true;
  auto tree = std::make_unique<ConfigTree>(options);
  if (is_file) {
    tree->load_file(source);
  } else {
    tree->load_string(source, "test.yaml");
  }
  for (const auto& [path, value] : overrides) tree->override_value(path, value);
  tree->instantiate();
  return tree;
}

// A small pendulum SARSA experiment; `prefix` is the path of the experiment, so that the same
// text works at the top level and inside experiment/multi. Both absolute and relative references.
std::string experiment(const std::string& prefix, const std::string& output, const std::string& indent) {
  std::string text = R"(
type: experiment/online_learning
trials: 22
test_interval: 10
output: )" + output + R"(
environment:
  type: environment/modeled
  model: {type: model/dynamical, control_step: 0.03, integration_steps: 5, dynamics: {type: dynamics/pendulum}}
  task: {type: task/pendulum/swingup, timeout: 2.99}
agent:
  type: agent/td
  policy:
    type: mapping/policy/value/q
    discretizer: {type: discretizer/uniform, min: PREFIX/environment/task/action_min, max: [3], steps: [3]}
    projector: {type: projector/tile_coding, tilings: 16, memory: 1048576, resolution: [0.31415, 3.1415, 3], wrapping: [6.283, 0, 0]}
    representation: {type: representation/parameterized/linear, memory: ../../projector/memory}
    sampler: {type: sampler/epsilon_greedy, epsilon: [0.05]}
  predictor:
    type: predictor/sarsa
    projector: ../../policy/projector
    representation: PREFIX/agent/policy/representation
    trace: {type: trace/enumerated/replacing}
test_agent:
  type: agent/fixed
  policy:
    type: mapping/policy/value/q
    discretizer: PREFIX/agent/policy/discretizer
    projector: PREFIX/agent/policy/projector
    representation: ../../../agent/policy/representation
    sampler: {type: sampler/greedy}
)";
  for (size_t p; (p = text.find("PREFIX")) != std::string::npos;) text.replace(p, 6, prefix);
  std::string out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out += (line.empty() ? "" : indent) + line + "\n";
  return out;
}

TEST(MultiExperiment, EachInstanceEqualsASeparateRunWithSeedPlusIndex) {
  const std::string dir = testing::temp_dir("multi_separate");
  const std::string out = dir + "/pend";
  for (int threads : {2, 1}) {
    const std::string multi = "experiment:\n  type: experiment/multi\n  instances: 2\n  threads: " +
                              std::to_string(threads) + "\n  experiment:" + experiment("experiment/experiment", out, "    ");
    tree_from(multi, false, 11, {})->get<Experiment>("experiment")->run();
    for (int i = 0; i < 2; ++i) {
      const std::string id = "@" + std::to_string(i);
      EXPECT_FALSE(rows(out + "-0" + id + ".txt").empty());
      // A separate run writes the same file names without the identity.
      tree_from("experiment:" + experiment("experiment", out, "  "), false, 11 + i, {})
          ->get<Experiment>("experiment")
          ->run();
      EXPECT_EQ(rows(out + "-0" + id + ".txt"), rows(out + "-0.txt")) << "instance " << i << ", " << threads << " threads";
      EXPECT_EQ(testing::read_file(out + id + ".yaml"), testing::read_file(out + ".yaml")) << "instance " << i;
    }
    // The instances are different replicates.
    EXPECT_NE(rows(out + "-0@0.txt"), rows(out + "-0@1.txt"));
  }
}

TEST(MultiExperiment, SampleConfigurationRunsReplicatesOfTheReferenceExperiment) {
  const std::string dir = testing::temp_dir("multi_cfg");
  const std::string out = dir + "/ref";
  auto multi = tree_from(testing::source_path("cfg/multi/pendulum_sarsa_tc.yaml"), true, 3,
                         {{"experiment/instances", "2"}, {"experiment/experiment/trials", "33"},
                          {"experiment/experiment/output", out}});
  multi->get<Experiment>("experiment")->run();
  for (int i = 0; i < 2; ++i) {
    tree_from(testing::source_path("cfg/pendulum/sarsa_tc.yaml"), true, 3 + i,
              {{"experiment/trials", "33"}, {"experiment/output", out}})
        ->get<Experiment>("experiment")
        ->run();
    const auto separate = rows(out + "-0.txt");
    ASSERT_EQ(separate.size(), 3u);
    EXPECT_EQ(rows(out + "-0@" + std::to_string(i) + ".txt"), separate) << "instance " << i;
  }
}

TEST(ConfigTreeRelocated, MovesASubtreeAndRebasesReferencesIntoIt) {
  const std::string yaml = R"(
vars:
  steps: [3]
experiment:
  type: experiment/multi
  instances: 1
  experiment:
    type: experiment/online_learning
    environment:
      type: environment/modeled
      model: {type: model/dynamical, dynamics: {type: dynamics/pendulum}}
      task: {type: task/pendulum/swingup}
    agent:
      type: agent/fixed
      policy:
        type: mapping/policy/value/q
        discretizer: {type: discretizer/uniform, min: [-3], max: experiment/experiment/environment/task/action_max, steps: vars/steps}
        projector: {type: projector/tile_coding, memory: 4096, resolution: [1, 1, 1]}
        representation: {type: representation/parameterized/linear, memory: ../../projector/memory}
        sampler: {type: sampler/greedy}
noise:
  type: sampler/ornstein_ohlenbeck
  discretizer: experiment/experiment/agent/policy/discretizer
  pub_sub_ou_state: /experiment/experiment/state
)";
  auto tree = testing::build(yaml, 4);
  ConfigTree::Options options = tree->options();
  options.seed = 9;
  auto copy = tree->relocated("experiment/experiment", "experiment", options);
  copy->instantiate();
  ASSERT_NE(copy->get<Experiment>("experiment"), nullptr);
  EXPECT_EQ(copy->find("experiment")->type_name(), "experiment/online_learning");
  // References from outside the moved subtree now point into the copy's own objects.
  Configurable* noise = copy->find("noise");
  Configurable* discretizer = copy->find("experiment/agent/policy/discretizer");
  ASSERT_NE(discretizer, nullptr);
  EXPECT_EQ(noise->configuration().object<Configurable>("discretizer"), discretizer);
  EXPECT_EQ(noise->configuration().object<Configurable>("pub_sub_ou_state"), copy->find("experiment/state"));
  EXPECT_NE(discretizer, tree->find("experiment/experiment/agent/policy/discretizer"));
  EXPECT_EQ(discretizer->path(), "experiment/agent/policy/discretizer");
  EXPECT_EQ(copy->seed(), 9u);
  // The copy is the configuration as written, with the prototype as the experiment (references
  // into the moved subtree are rebased when they are resolved, so its text is unchanged), and its
  // dump names the copy's own seed.
  const std::string source = copy->source();
  EXPECT_EQ(source.find("experiment/multi"), std::string::npos) << source;
  const std::string dump = copy->dump();
  EXPECT_EQ(dump.find("experiment/multi"), std::string::npos) << dump;
  EXPECT_NE(dump.find("seed: 9"), std::string::npos) << dump;
  EXPECT_THROW(tree->relocated("experiment/nothing", "experiment", options), ConfigError);
}

TEST(MultiExperiment, ReportsConfigurationErrorsOfTheInstances) {
  const std::string e = testing::build_error(R"(
experiment:
  type: experiment/multi
  instances: 2
  experiment:
    type: experiment/online_learning
    test_interval: 3
    environment:
      type: environment/modeled
      model: {type: model/dynamical, dynamics: {type: dynamics/pendulum}}
      task: {type: task/pendulum/swingup}
    agent:
      type: agent/fixed
      policy: {type: mapping/policy/random}
)");
  EXPECT_NE(e.find("test_agent"), std::string::npos) << e;
}

}  // namespace
}  // namespace grl
