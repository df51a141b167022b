// Benchmarks of the core hot paths: pendulum stepping (against a bare hand-written loop of the
// same equations), tile-coding projection, SARSA(lambda) updates, and building a large linear
// representation. Run: build/release/bin/grl_bench --benchmark_filter=Core
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "grl/core/rng.h"
#include "grl/core/tree.h"
#include "grl/environments/environment.h"
#include "grl/predictors/predictor.h"
#include "grl/projectors/projector.h"
#include "grl/representations/representation.h"

namespace grl {
namespace {

std::unique_ptr<ConfigTree> build(const std::string& yaml) {
  auto tree = std::make_unique<ConfigTree>();
  tree->load_string(yaml, "bench");
  tree->instantiate();
  return tree;
}

const char* kPendulum = R"(
environment:
  type: environment/modeled
  model: {type: model/dynamical, control_step: 0.03, integration_steps: 5, dynamics: {type: dynamics/pendulum}}
  task: {type: task/pendulum/swingup}
)";

// The bare loop and the environment step follow the same trajectories as a random-policy grld
// run (cfg/pendulum/random.yaml): episodes of 100 control steps from the hanging rest state,
// each step with a voltage drawn uniformly from [-3, 3]. (The cost of libm's sin depends on its
// argument, so a loop that drives the pendulum elsewhere is not a fair baseline.)
constexpr int kEpisodeSteps = 100;

// The same five RK4 substeps written by hand, on plain doubles.
void Core_PendulumBareLoop(benchmark::State& state) {
  const double J = 0.000191, m = 0.055, g = 9.81, l = 0.042, b = 0.000003, K = 0.0536, R = 9.5;
  double th = M_PI, w = 0, t = 0, u = 0;
  const double h = 0.03 / 5;
  auto f = [&](double x0, double x1, double* d0, double* d1) {
    *d0 = x1;
    *d1 = (1 / J) * (m * g * l * std::sin(x0) - b * x1 - (K * K / R) * x1 + (K / R) * u);
  };
  Rng rng(1);
  int k = 0;
  for (auto _ : state) {
    u = rng.uniform(-3, 3);
    for (int s = 0; s < 5; ++s) {
      double a0, a1, b0, b1, c0, c1, d0, d1;
      f(th, w, &a0, &a1);
      a0 *= h, a1 *= h;
      f(th + a0 / 2, w + a1 / 2, &b0, &b1);
      b0 *= h, b1 *= h;
      f(th + b0 / 2, w + b1 / 2, &c0, &c1);
      c0 *= h, c1 *= h;
      f(th + c0, w + c1, &d0, &d1);
      d0 *= h, d1 *= h;
      th += (a0 + 2 * b0 + 2 * c0 + d0) / 6;
      w += (a1 + 2 * b1 + 2 * c1 + d1) / 6;
      t += h;
    }
    benchmark::DoNotOptimize(th);
    benchmark::DoNotOptimize(w);
    if (++k == kEpisodeSteps) {
      th = M_PI, w = 0, t = 0, k = 0;
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(Core_PendulumBareLoop);

// One control step through the Environment interface (model + task + state signal).
void Core_PendulumEnvironmentStep(benchmark::State& state) {
  auto tree = build(kPendulum);
  auto* env = tree->get<Environment>("environment");
  Observation obs;
  env->start(0, &obs);
  Vector action(1);
  double reward;
  int terminal;
  Rng rng(1);
  int k = 0;
  for (auto _ : state) {
    action[0] = rng.uniform(-3, 3);
    env->step(action, &obs, &reward, &terminal);
    if (++k == kEpisodeSteps) {
      env->start(0, &obs);
      k = 0;
    }
    benchmark::DoNotOptimize(reward);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(Core_PendulumEnvironmentStep);

// Tile coding of a 3-D observation-action input, 16 tilings (one Projection per call).
void Core_TileCodingProjection(benchmark::State& state) {
  auto tree = build(R"(
p: {type: projector/tile_coding, tilings: 16, memory: 8388608, resolution: [0.31415, 3.1415, 3], wrapping: [6.283, 0, 0]}
)");
  auto* p = tree->get<Projector>("p");
  std::vector<Vector> variants(3, Vector(1));
  variants[0][0] = -3;
  variants[1][0] = 0;
  variants[2][0] = 3;
  std::vector<Projection> out;
  Vector obs(2);
  double x = 0;
  for (auto _ : state) {
    obs << x, 1.0;  // a new input every call: no cached projections
    x += 0.001;
    p->project(obs, variants, &out);
    benchmark::DoNotOptimize(out[0].indices.data());
  }
  state.SetItemsProcessed(state.iterations() * 3);
  state.SetLabel("items = projections");
}
BENCHMARK(Core_TileCodingProjection);

// SARSA(lambda) updates with tile coding and a replacing trace along a pendulum-like trajectory.
void Core_SarsaUpdate(benchmark::State& state) {
  auto tree = build(R"(
projector: {type: projector/tile_coding, tilings: 16, memory: 8388608, resolution: [0.31415, 3.1415, 3], wrapping: [6.283, 0, 0]}
representation: {type: representation/parameterized/linear, memory: 8388608}
predictor: {type: predictor/sarsa, projector: projector, representation: representation, trace: {type: trace/enumerated/replacing}}
)");
  auto* predictor = tree->get<Predictor>("predictor");
  Transition t;
  t.prev_obs = Vector(2);
  t.obs = Vector(2);
  t.prev_action = Vector::Constant(1, 3);
  t.action = Vector::Constant(1, -3);
  t.reward = -1;
  double phase = 0;
  for (auto _ : state) {
    t.prev_obs << std::fmod(phase, 6.283), 2 * std::sin(phase);
    phase += 0.05;
    t.obs << std::fmod(phase, 6.283), 2 * std::sin(phase);
    predictor->update(t);
    std::swap(t.prev_action, t.action);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(Core_SarsaUpdate);

// Building (and resetting) a 2^26-entry linear representation.
void Core_LinearRepresentationStartup(benchmark::State& state) {
  for (auto _ : state) {
    auto tree = build("r: {type: representation/parameterized/linear, memory: 67108864}\n");
    benchmark::DoNotOptimize(tree.get());
  }
}
BENCHMARK(Core_LinearRepresentationStartup)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace grl
