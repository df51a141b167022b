// task/lua (addons/lua): ns per control step of the pendulum swing-up written in Lua
// (cfg/lua/pendulum_swingup.lua) next to the C++ task/pendulum/swingup, both in
// environment/modeled with model/dynamical + dynamics/pendulum. Skipped without the add-on.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "grl/core/configurable.h"
#include "grl/core/tree.h"
#include "grl/environments/environment.h"

namespace {

void run_pendulum(benchmark::State& state, const std::string& task) {
  if (grl::Registry::instance().find("task/lua") == nullptr) {
    state.SkipWithError("the lua add-on is not built");
    return;
  }
  grl::ConfigTree tree;
  tree.load_string(R"(
environment:
  type: environment/modeled
  model:
    type: model/dynamical
    control_step: 0.03
    integration_steps: 5
    dynamics:
      type: dynamics/pendulum
  task:
)" + task,
                   "bench.yaml");
  tree.instantiate();
  grl::Environment* env = tree.get<grl::Environment>("environment");
  grl::Observation obs;
  env->start(0, &obs);
  grl::Vector action = grl::Vector::Constant(1, 3);
  double reward;
  int terminal = 0;
  int64_t n = 0;
  for (auto _ : state) {
    if (++n % 20 == 0) action[0] = -action[0];
    env->step(action, &obs, &reward, &terminal);
    if (terminal) env->start(0, &obs);
    benchmark::DoNotOptimize(obs.v.data());
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_LuaPendulumSwingup(benchmark::State& state) {
  run_pendulum(state, "    type: task/lua\n    file: cfg/lua/pendulum_swingup.lua\n");
}
BENCHMARK(BM_LuaPendulumSwingup);

void BM_NativePendulumSwingup(benchmark::State& state) {
  run_pendulum(state, "    type: task/pendulum/swingup\n");
}
BENCHMARK(BM_NativePendulumSwingup);

}  // namespace
