// Cost per call of the samplers, policies and agents of the policies area, built from YAML as
// users configure them. Results and the command: docs/performance/policies.md.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "grl/agents/agent.h"
#include "grl/core/tree.h"
#include "grl/policies/policy.h"
#include "grl/samplers/sampler.h"

namespace grl {
namespace {

std::unique_ptr<ConfigTree> build(const std::string& yaml) {
  auto tree = std::make_unique<ConfigTree>();
  tree->load_string(yaml, "bench.yaml");
  tree->instantiate();
  return tree;
}

// ---- Samplers over n values ------------------------------------------------------------------

void sampler(benchmark::State& state, const std::string& yaml) {
  const int n = static_cast<int>(state.range(0));
  auto tree = build("d: {type: discretizer/uniform, min: [-2], max: [2], steps: [" + std::to_string(n) +
                    "]}\nsampler: " + yaml + "\n");
  auto* s = tree->get<Sampler>("sampler");
  Vector values(n);
  for (int k = 0; k < n; ++k) values[k] = -std::abs(k - n / 3.0);
  ActionType type;
  double t = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s->sample(t, values, &type));
    t = t > 100 ? 0 : t + 1;
  }
}

void BM_Greedy(benchmark::State& s) { sampler(s, "{type: sampler/greedy}"); }
void BM_EpsilonGreedy(benchmark::State& s) { sampler(s, "{type: sampler/epsilon_greedy, epsilon: [0.05]}"); }
void BM_Softmax(benchmark::State& s) { sampler(s, "{type: sampler/softmax, tau: 1}"); }
void BM_OrnsteinUhlenbeck(benchmark::State& s) { sampler(s, "{type: sampler/ornstein_ohlenbeck, discretizer: d}"); }
void BM_Pada(benchmark::State& s) { sampler(s, "{type: sampler/pada, discretizer: d, delta: [0.5]}"); }
void BM_PadaOrnsteinUhlenbeck(benchmark::State& s) {
  sampler(s, "{type: sampler/pada_ornstein_ohlenbeck, discretizer: d, pada: {type: sampler/pada, discretizer: d, delta: [0.5]}}");
}
BENCHMARK(BM_Greedy)->Arg(3)->Arg(27);
BENCHMARK(BM_EpsilonGreedy)->Arg(3)->Arg(27);
BENCHMARK(BM_Softmax)->Arg(3)->Arg(27);
BENCHMARK(BM_OrnsteinUhlenbeck)->Arg(3)->Arg(27);
BENCHMARK(BM_Pada)->Arg(3)->Arg(27);
BENCHMARK(BM_PadaOrnsteinUhlenbeck)->Arg(3)->Arg(27);

// ---- Policies on a 4-D observation ---------------------------------------------------------

void policy(benchmark::State& state, const std::string& yaml) {
  auto tree = build("policy: " + yaml + "\n");
  auto* p = tree->get<Policy>("policy");
  Observation obs;
  obs.v = Vector::Constant(4, 0.1);
  Action a;
  double t = 0;
  for (auto _ : state) {
    p->act(t, obs, &a);
    benchmark::DoNotOptimize(a.v.data());
    t = t > 100 ? 0 : t + 1;
  }
}

void BM_Pid(benchmark::State& s) {
  policy(s, "{type: mapping/policy/parameterized/pid, setpoint: [0, 0, 0, 0], outputs: 1, p: [1, 2, 3, 4], "
            "i: [0.1, 0.1, 0.1, 0.1], d: [1, 1, 1, 1], il: [1, 1, 1, 1], action_min: [-1], action_max: [1]}");
}
void BM_StateFeedback(benchmark::State& s) {
  policy(s, "{type: mapping/policy/parameterized/state_feedback, operating_state: [0, 0, 0, 0], "
            "operating_action: [0], gains: [1, 2, 3, 4], output_min: [-1], output_max: [1]}");
}
void BM_PostNoise(benchmark::State& s) {
  policy(s, "{type: mapping/policy/post/noise, sigma: [0.1], theta: [0.2], output_min: [-1], output_max: [1], "
            "policy: {type: mapping/policy/parameterized/state_feedback, operating_state: [0, 0, 0, 0], "
            "operating_action: [0], gains: [1, 2, 3, 4]}}");
}
BENCHMARK(BM_Pid);
BENCHMARK(BM_StateFeedback);
BENCHMARK(BM_PostNoise);

// ---- Agents: overhead of the wrappers around a PID agent ------------------------------------

void agent(benchmark::State& state, const std::string& yaml) {
  auto tree = build(yaml);
  auto* a = tree->get<Agent>("agent");
  Observation obs;
  obs.v = Vector::Constant(2, 0.1);
  Action action;
  a->start(obs, &action);
  double x = 0.5;
  for (auto _ : state) {
    obs.v[0] = x = -x;
    a->step(1, obs, 0.5, &action);
    benchmark::DoNotOptimize(action.v.data());
  }
}

const char* kPidAgent = "{type: agent/fixed, policy: {type: mapping/policy/parameterized/pid, setpoint: [0, 0], p: [1, 1]}}";

void BM_FixedPidAgent(benchmark::State& s) { agent(s, std::string("agent: ") + kPidAgent + "\n"); }
void BM_ExclusiveMaster(benchmark::State& s) {
  agent(s, std::string("agent:\n  type: agent/master/exclusive\n  agent1: {type: agent/sub/compartmentalized, "
                       "min: [-1, -1], max: [0, 1], agent: ") + kPidAgent +
               "}\n  agent2: {type: agent/sub/compartmentalized, min: [0, -1], max: [1, 1], agent: " + kPidAgent + "}\n");
}
void BM_FilteringAgent(benchmark::State& s) {
  agent(s, std::string("agent: {type: agent/filtering, observation_idx: [1, 0], action_idx: [0, -1], agent: ") +
               kPidAgent + "}\n");
}
BENCHMARK(BM_FixedPidAgent);
BENCHMARK(BM_ExclusiveMaster);
BENCHMARK(BM_FilteringAgent);

}  // namespace
}  // namespace grl
