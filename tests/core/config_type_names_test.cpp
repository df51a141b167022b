// Type names: shortened names (unique suffix), ambiguous and unknown names, and the older and newer
// spellings of config facts section 7 as aliases.
#include <gtest/gtest.h>

#include <set>

#include "core/probe.h"
#include "support/test_util.h"

namespace grl::testing {
namespace {

std::string resolve_error(const std::string& name) {
  try {
    Registry::instance().resolve(name);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigTypeNames, UniqueSuffixResolvesToTheFullName) {
  const Registry& r = Registry::instance();
  EXPECT_EQ(r.resolve("policy/random").name, "mapping/policy/random");
  EXPECT_EQ(r.resolve("policy/discrete/random").name, "mapping/policy/discrete/random");
  EXPECT_EQ(r.resolve("pendulum/swingup").name, "task/pendulum/swingup");
  EXPECT_EQ(r.resolve("online_learning").name, "experiment/online_learning");
  auto tree = build(
      "p: {type: mapping/policy/random, output_min: [0], output_max: [1]}\n"
      "q: {type: policy/random, output_min: [0], output_max: [1]}");
  EXPECT_EQ(tree->find("q")->type_name(), "mapping/policy/random");
  EXPECT_EQ(&tree->find("q")->type(), &tree->find("p")->type());
}

TEST(ConfigTypeNames, AmbiguousSuffixListsTheCandidates) {
  // 'uniform' ends discretizer/uniform and random_generator/uniform (and maybe more, later).
  const std::string e = resolve_error("uniform");
  EXPECT_TRUE(contains(e, "type 'uniform' is ambiguous")) << e;
  EXPECT_TRUE(contains(e, "discretizer/uniform")) << e;
  EXPECT_TRUE(contains(e, "random_generator/uniform")) << e;
  const std::string b = build_error("x:\n  type: random\n");
  EXPECT_TRUE(contains(b, "test.yaml:2:")) << b;
  EXPECT_TRUE(contains(b, "x: type 'random' is ambiguous")) << b;
  EXPECT_TRUE(contains(b, "mapping/policy/random")) << b;
  EXPECT_TRUE(contains(b, "mapping/policy/discrete/random")) << b;
}

TEST(ConfigTypeNames, WhereTheKindIsKnownOnlyTypesOfThatKindAreCandidates) {
  // Two types end in 'uniform', but only one of them is a random_generator.
  auto tree = build("p: {type: testing/probe, generator: {type: uniform}}");
  EXPECT_EQ(tree->get<Probe>("p")->generator->type_name(), "random_generator/uniform");
  // 'pendulum' alone names dynamics/pendulum; where a task is expected that is not one.
  const std::string e = build_error(R"(
env:
  type: environment/modeled
  model: {type: model/dynamical, dynamics: {type: dynamics/pendulum}}
  task: {type: pendulum}
)");
  EXPECT_TRUE(contains(e, "env/task")) << e;
  EXPECT_TRUE(contains(e, "expected a type starting with 'task'")) << e;
}

TEST(ConfigTypeNames, UnknownTypeSuggestsTheClosestName) {
  const std::string e = build_error("x:\n  type: predictor/sarza\n");
  EXPECT_TRUE(contains(e, "test.yaml:2:")) << e;
  EXPECT_TRUE(contains(e, "x: unknown type 'predictor/sarza'")) << e;
  EXPECT_TRUE(contains(e, "did you mean 'predictor/sarsa'?")) << e;
  // Where the kind is known, the message says what was expected.
  const std::string k =
      build_error("p: {type: testing/probe, generator: {type: random_generator/unifrom}}");
  EXPECT_TRUE(contains(k, "p/generator")) << k;
  EXPECT_TRUE(contains(k, "expected a type starting with 'random_generator'")) << k;
  EXPECT_TRUE(contains(k, "did you mean 'random_generator/uniform'?")) << k;
}

// Config facts section 7: each group lists the spellings of one type over time (older and newer
// names, the manual's name among them). Whenever the registry knows any spelling of a group, all
// of them must resolve to the same registered type, so files of every era run. Groups whose type
// does not exist yet are skipped; they are covered automatically once it is added.
const std::vector<std::vector<std::string>> kSpellings = {
    {"policy/q", "policy/discrete/q", "mapping/policy/discrete/q", "mapping/policy/value/q",
     "mapping/policy/discrete/value/q", "policy/discrete/value/q"},
    {"policy/discrete/v", "mapping/policy/value/v", "mapping/policy/discrete/value/v",
     "policy/discrete/value/v"},
    {"policy/discrete/q/bounded", "mapping/policy/value/q/bounded",
     "mapping/policy/discrete/value/q/bounded"},
    {"policy/discrete/q/ucb", "mapping/policy/value/q/ucb", "mapping/policy/discrete/value/ucb"},
    {"policy/action_probability", "mapping/policy/action_probability",
     "mapping/policy/discrete/action_probability"},
    {"policy/random", "mapping/policy/random"},
    {"policy/discrete/random", "mapping/policy/discrete/random"},
    {"policy/action", "mapping/policy/action"},
    {"policy/action/deterministic", "policy/parameterized/continuous",
     "policy/parameterized/action", "mapping/policy/parameterized/action"},
    {"policy/parameterized/pid", "mapping/policy/parameterized/pid"},
    {"policy/parameterized/pidt", "mapping/policy/parameterized/pidt"},
    {"policy/parameterized/state_feedback", "mapping/policy/parameterized/state_feedback"},
    {"policy/feed_forward", "mapping/policy/feed_forward"},
    {"policy/mcts", "mapping/policy/mcts"},
    {"policy/uct", "mapping/policy/uct"},
    {"policy/sample_feedback", "mapping/policy/sample_feedback"},
    {"policy/post/noise", "mapping/policy/post/noise"},
    {"policy/nmpc", "mapping/policy/nmpc"},
    {"policy/nmpc_th", "mapping/policy/nmpc_th"},
    {"policy/mhe_nmpc", "mapping/policy/mhe_nmpc"},
    {"solver/lqr", "solver/policy/lqr"},
    {"solver/ilqg", "solver/policy/ilqg"},
    {"predictor/sarsa", "predictor/critic/sarsa"},
    {"predictor/expected_sarsa", "predictor/critic/expected_sarsa"},
    {"predictor/ggq", "predictor/critic/ggq"},
    {"predictor/advantage", "predictor/critic/advantage"},
    {"predictor/td", "predictor/critic/td"},
    {"predictor/qv", "predictor/critic/qv"},
    {"predictor/ac/deterministic", "predictor/ac/action"},
    {"predictor/ac/stochastic", "predictor/ac/probability"},
    {"projector/tilecoding", "projector/tile_coding"},
    {"projector/neighbor", "projector/neighbor/ann", "projector/sample/ann"},
    {"projector/normalizing", "projector/pre/normalizing"},
    {"representation/tensorflow", "representation/parameterized/tensorflow"},
    {"visualization/value_function", "visualization/field/value_function",
     "visualization/field/value"},
    {"visualization/field/policy", "visualization/field/policy/action",
     "visualization/field/mapping"},
    {"agent/td/leo", "agent/leo/td"},
    {"policy/zeromq", "agent/zeromq", "agent/communicator"},
    {"communicator/zeromq", "communicator/zeromq/pub_sub"},
    {"state", "signal/vector"},
    {"trajectory", "signal/matrix"},
    {"sampler/ornstein_ohlenbeck2", "sampler/ac_ornstein_ohlenbeck"},
    {"task/compass_walker/lc", "task/compass_walker/vrefu"},
    {"task/compass_walker/lcu", "task/compass_walker/vrefu"},
    {"task/leoSquat", "task/leoSquatFA", "task/leoSquattingFA", "task/leo_squatting"},
    {"behavior/leo_switching_walk", "behavior/leo_walk_sym"},
    {"behavior/leo_switching_squat", "behavior/leo_squat_sym"},
    {"agent/leo_learn_squatting", "agent/leo_squatting_agent"},
};

// Old names that were split into several types: they must resolve to one of them.
const std::vector<std::pair<std::string, std::vector<std::string>>> kSplit = {
    {"projector/grid", {"projector/grid/index", "projector/grid/position"}},
    {"projector/rbf", {"projector/rbf/triangle", "projector/rbf/gauss"}},
    {"projector/power", {"projector/monomial"}},
    {"sampler/epsilon_greedy_ou",
     {"sampler/ornstein_ohlenbeck", "sampler/pada", "sampler/epsilon_ornstein_ohlenbeck",
      "sampler/epsilon_pada", "sampler/ac_ornstein_ohlenbeck"}},
    {"agent/master", {"agent/master/exclusive", "agent/master/sequential"}},
};

TEST(ConfigTypeNames, EverySpellingOfSection7ResolvesToTheSameType) {
  const Registry& r = Registry::instance();
  int covered = 0;
  for (const auto& group : kSpellings) {
    const TypeInfo* type = nullptr;
    for (const std::string& name : group) {
      if ((type = r.find(name)) != nullptr) break;
    }
    if (type == nullptr) continue;
    ++covered;
    for (const std::string& name : group) {
      const std::string e = resolve_error(name);
      EXPECT_EQ(e, "") << name << " (a spelling of " << type->name << ")";
      if (!e.empty()) continue;
      EXPECT_EQ(&r.resolve(name), type)
          << name << " resolves to " << r.resolve(name).name << ", expected " << type->name;
    }
  }
  // The types of the first experiment are always there.
  EXPECT_GE(covered, 6);
  for (const auto& [old_name, targets] : kSplit) {
    // Where the manual itself still has the old name (projector/rbf), it is the canonical type.
    if (r.find(old_name) != nullptr && r.find(old_name)->name == old_name) continue;
    std::set<const TypeInfo*> present;
    for (const std::string& t : targets)
      if (const TypeInfo* info = r.find(t)) present.insert(info);
    if (present.empty()) continue;
    const std::string e = resolve_error(old_name);
    EXPECT_EQ(e, "") << old_name;
    if (!e.empty()) continue;
    EXPECT_TRUE(present.count(&r.resolve(old_name)))
        << old_name << " resolves to " << r.resolve(old_name).name;
  }
}

TEST(ConfigTypeNames, OldFilesBuildTheCanonicalTypesAndAreWrittenBackWithThem) {
  auto tree = build(R"(
env:
  type: environment/modeled
  model: {type: model/dynamical, dynamics: {type: dynamics/pendulum}}
  task: {type: task/pendulum/swingup}
policy:
  type: policy/discrete/q
  discretizer: {type: discretizer/uniform, steps: [3]}
  projector: {type: projector/tilecoding, tilings: 2, memory: 256, resolution: [1, 1, 1]}
  representation: {type: representation/linear, memory: 256}
  sampler: {type: sampler/greedy}
predictor:
  type: predictor/critic/sarsa
  projector: policy/projector
  representation: policy/representation
  trace: {type: trace/enumerated/replacing}
)");
  EXPECT_EQ(tree->find("policy")->type_name(), "mapping/policy/value/q");
  EXPECT_EQ(tree->find("policy/projector")->type_name(), "projector/tile_coding");
  EXPECT_EQ(tree->find("policy/representation")->type_name(),
            "representation/parameterized/linear");
  EXPECT_EQ(tree->find("predictor")->type_name(), "predictor/sarsa");
  const std::string dump = tree->dump();
  EXPECT_TRUE(contains(dump, "type: predictor/sarsa")) << dump;
  EXPECT_FALSE(contains(dump, "critic")) << dump;
}

}  // namespace
}  // namespace grl::testing
