// Update cost of every predictor on the pendulum pieces of the sample configurations: hashed tile
// coding with 16 tilings (2-D state, 3-D state-action), linear representations of 8M parameters,
// replacing traces with gamma lambda = 0.97 * 0.65 (at most 9 entries), 3 discrete actions.
// Transitions cycle through 4096 random states; an episode boundary every 100 updates.
//
//   build/release/bin/grl_bench --benchmark_filter=Predictor
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "grl/core/rng.h"
#include "grl/core/tree.h"
#include "grl/predictors/predictor.h"

namespace grl {
namespace {

const char* kPieces = R"(
state: {type: projector/tile_coding, tilings: 16, memory: 8388608, resolution: [0.31415, 3.1415], wrapping: [6.283, 0]}
pair: {type: projector/tile_coding, tilings: 16, memory: 8388608, resolution: [0.31415, 3.1415, 3], wrapping: [6.283, 0, 0]}
actions: {type: discretizer/uniform, min: [-3], max: [3], steps: [3]}
)";

std::string rep(const std::string& name, int outputs = 1) {
  return name +
         ": {type: representation/parameterized/linear, init_min: [0], init_max: [1], memory: "
         "8388608, outputs: " +
         std::to_string(outputs) + "}\n";
}

// The actor: outputs limited to the pendulum's voltage range, as in the sample configurations.
const char* kActor =
    "u: {type: representation/parameterized/linear, init_min: [0], init_max: [0], memory: 8388608, "
    "outputs: 1, "
    "output_min: [-3], output_max: [3], limit: 1}\n";

struct Case {
  const char* name;
  std::string yaml;
};

std::vector<Case> cases() {
  const std::string trace = "{type: trace/enumerated/replacing}";
  const std::string eps =
      "{type: mapping/policy/value/q, discretizer: actions, projector: pair, representation: q, "
      "sampler: {type: sampler/epsilon_greedy, epsilon: [0.05]}}";
  const std::string greedy =
      "{type: mapping/policy/value/q, discretizer: actions, projector: pair, representation: q, "
      "sampler: {type: sampler/greedy}}";
  return {
      {"sarsa",
       rep("q") + "predictor: {type: predictor/sarsa, projector: pair, representation: q, trace: " +
           trace + "}\n"},
      {"td", rep("v") +
                 "predictor: {type: predictor/td, projector: state, representation: v, trace: " +
                 trace + "}\n"},
      {"expected_sarsa", rep("q") + "policy: " + eps +
                             "\npredictor: {type: predictor/expected_sarsa, projector: pair, "
                             "representation: q, policy: policy, "
                             "trace: " +
                             trace + "}\n"},
      {"qv", rep("q") + rep("v") +
                 "predictor: {type: predictor/qv, q_projector: pair, q_representation: q, "
                 "v_projector: state, "
                 "v_representation: v, trace: " +
                 trace + "}\n"},
      {"advantage", rep("q") +
                        "predictor: {type: predictor/advantage, kappa: 0.5, discretizer: actions, "
                        "projector: pair, "
                        "representation: q, trace: " +
                        trace + "}\n"},
      {"ggq", rep("q", 2) + "policy: " + greedy +
                  "\npredictor: {type: predictor/ggq, projector: pair, representation: q, policy: "
                  "policy}\n"},
      {"ac_action", rep("v") + kActor +
                        "predictor: {type: predictor/ac/action, critic_projector: state, "
                        "critic_representation: v, "
                        "critic_trace: " +
                        trace + ", actor_projector: state, actor_representation: u}\n"},
      {"ac_probability",
       rep("v") + rep("q") +
           "predictor: {type: predictor/ac/probability, critic_projector: state, "
           "critic_representation: v, "
           "critic_trace: " +
           trace + ", actor_projector: pair, actor_representation: q, discretizer: actions}\n"},
      {"ac_q",
       rep("q") + kActor +
           "predictor: {type: predictor/ac/q, critic_projector: pair, critic_representation: q, "
           "critic_trace: " +
           trace + ", actor_projector: state, actor_representation: u}\n"},
      {"ac_qv", rep("q") + rep("v") + kActor +
                    "predictor: {type: predictor/ac/qv, critic_q_projector: pair, "
                    "critic_q_representation: q, "
                    "critic_v_projector: state, critic_v_representation: v, critic_v_trace: " +
                    trace + ", actor_projector: state, actor_representation: u}\n"},
      {"dpg", rep("v") + rep("g") + kActor +
                  "predictor: {type: predictor/dpg, projector: state, critic_representation: v, "
                  "critic_trace: " +
                  trace + ", advantage_representation: g, actor_representation: u}\n"},
      {"multi",
       rep("v") + rep("q") +
           "predictor: {type: predictor/multi, predictor1: {type: predictor/td, projector: state, "
           "representation: v, "
           "trace: " +
           trace +
           "}, predictor2: {type: predictor/sarsa, projector: pair, representation: q, trace: " +
           trace + "}}\n"},
  };
}

std::vector<Transition> transitions(size_t n) {
  Rng rng(42);
  std::vector<Transition> ts(n);
  auto obs = [&] {
    Vector o(2);
    o << rng.uniform(0, 6.283), rng.uniform(-20, 20);
    return o;
  };
  auto action = [&] {
    return Vector::Constant(1, -3.0 + 3.0 * static_cast<double>(rng.integer(3)));
  };
  for (Transition& t : ts) {
    t.prev_obs = obs();
    t.prev_action = action();
    t.reward = rng.uniform(-50, 0);
    t.obs = obs();
    t.action = action();
  }
  return ts;
}

void update(benchmark::State& state, const Case& c) {
  ConfigTree tree;
  tree.load_string(std::string(kPieces) + c.yaml, c.name);
  tree.instantiate();
  Predictor* p = tree.get<Predictor>("predictor");
  const std::vector<Transition> ts = transitions(4096);
  for (size_t i = 0; i < 2 * ts.size(); ++i) p->update(ts[i % ts.size()]);  // touch the memory once
  size_t i = 0;
  for (auto _ : state) {
    if (i % 100 == 0) p->finalize();
    p->update(ts[i % ts.size()]);
    ++i;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

const bool registered = [] {
  static const std::vector<Case> all = cases();
  for (const Case& c : all)
    benchmark::RegisterBenchmark((std::string("Predictor/update/") + c.name).c_str(),
                                 [&c](benchmark::State& s) { update(s, c); });
  return true;
}();

}  // namespace
}  // namespace grl
