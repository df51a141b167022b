// Benchmarks of the core hot paths: pendulum stepping (against a bare hand-written loop of the
// same equations), tile-coding projection, SARSA(lambda) updates, and building a large linear
// representation. Run: build/release/bin/grl_bench --benchmark_filter=Core
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "grl/agents/agent.h"
#include "grl/core/math.h"
#include "grl/core/rng.h"
#include "grl/core/tree.h"
#include "grl/environments/environment.h"
#include "grl/predictors/predictor.h"
#include "grl/projectors/projector.h"
#include "grl/representations/representation.h"
#include "grl/traces/trace.h"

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

// The sine of the loop: grl::sine (include/grl/core/math.h), which dynamics/pendulum uses, or
// the C library's sin for comparison with loops written against it.
struct GrlSine {
  static double f(double x) { return sine(x); }
};
struct LibmSin {
  static double f(double x) { return std::sin(x); }
};

// The same five RK4 substeps written by hand, on plain doubles: one control step of 0.03 s at
// voltage u.
template <class Sin = GrlSine>
inline void bare_pendulum_step(double* th, double* w, double u) {
  constexpr double J = 0.000191, m = 0.055, g = 9.81, l = 0.042, b = 0.000003, K = 0.0536, R = 9.5;
  constexpr double h = 0.03 / 5;
  auto f = [u](double x0, double x1, double* d0, double* d1) {
    *d0 = x1;
    *d1 = (1 / J) * (m * g * l * Sin::f(x0) - b * x1 - (K * K / R) * x1 + (K / R) * u);
  };
  // The midpoints as x + k (h / 2), as rk4_steps forms them (the same doubles as x + (k h) / 2).
  constexpr double half = h / 2;
  for (int s = 0; s < 5; ++s) {
    double a0, a1, b0, b1, c0, c1, d0, d1;
    f(*th, *w, &a0, &a1);
    f(*th + a0 * half, *w + a1 * half, &b0, &b1);
    a0 *= h, a1 *= h;
    f(*th + b0 * half, *w + b1 * half, &c0, &c1);
    b0 *= h, b1 *= h;
    c0 *= h, c1 *= h;
    f(*th + c0, *w + c1, &d0, &d1);
    d0 *= h, d1 *= h;
    *th += (a0 + 2 * b0 + 2 * c0 + d0) / 6;
    *w += (a1 + 2 * b1 + 2 * c1 + d1) / 6;
  }
}

template <class Sin>
void pendulum_bare_loop(benchmark::State& state) {
  double th = M_PI, w = 0;
  Rng rng(1);
  int k = 0;
  for (auto _ : state) {
    bare_pendulum_step<Sin>(&th, &w, rng.uniform(-3, 3));
    benchmark::DoNotOptimize(th);
    benchmark::DoNotOptimize(w);
    if (++k == kEpisodeSteps) {
      th = M_PI, w = 0, k = 0;
    }
  }
  state.SetItemsProcessed(state.iterations());
}
void Core_PendulumBareLoop(benchmark::State& state) { pendulum_bare_loop<GrlSine>(state); }
BENCHMARK(Core_PendulumBareLoop);
void Core_PendulumBareLoopLibmSin(benchmark::State& state) { pendulum_bare_loop<LibmSin>(state); }
BENCHMARK(Core_PendulumBareLoopLibmSin);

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
  const std::vector<Vector> variants = {Vector::Constant(1, -3.0), Vector::Constant(1, 0.0), Vector::Constant(1, 3.0)};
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

// The replacing trace of sarsa_tc.yaml on its own: every step a projection of 16 features joins
// the trace with decay 0.6305 (which keeps 9 entries). In the first variant the linear
// representation first takes the step at the projection and then through the trace, as SARSA
// does (predictors/td_common.h). The features are drawn from a pool of range(0) features: a
// small pool makes most incoming features replace older occurrences (the owner table's work),
// a large one makes the parameter table large.
void trace_steps(benchmark::State& state, bool update) {
  auto tree = build(R"(
r: {type: representation/parameterized/linear, memory: 8388608}
t: {type: trace/enumerated/replacing}
)");
  auto* r = tree->get<Representation>("r");
  auto* t = tree->get<Trace>("t");
  const uint64_t pool = static_cast<uint64_t>(state.range(0));
  Rng rng(3);
  std::vector<Projection> steps(1024);
  for (Projection& p : steps) {
    p.set_index(16);
    for (int64_t& k : p.indices) k = static_cast<int64_t>(rng.integer(pool) * 2654435761u % 8388608u);
  }
  size_t k = 0;
  for (auto _ : state) {
    const Projection& p = steps[k++ & 1023];
    if (update) {
      r->update_toward(p, 0.0, 0.001);
      if (t->size() > 0) r->update(*t, 0.001);
    }
    t->add(p, 0.97 * 0.65);
  }
  state.SetItemsProcessed(state.iterations());
}
void Core_ReplacingTraceStep(benchmark::State& state) { trace_steps(state, true); }
BENCHMARK(Core_ReplacingTraceStep)->Arg(3000)->Arg(300000);
void Core_ReplacingTraceAdd(benchmark::State& state) { trace_steps(state, false); }
BENCHMARK(Core_ReplacingTraceAdd)->Arg(3000)->Arg(300000);

// --- The learning step of the reference experiment, through the framework and by hand --------
//
// Both run learning episodes of cfg/pendulum/sarsa_tc.yaml (100 steps of 0.03 s from the hanging
// rest state; SARSA(lambda) with alpha 0.2, gamma 0.97, lambda 0.65, epsilon 0.05 over the
// voltages {-3, 0, 3}; 16 hashed tilings of (phi, omega, u) into 2^23 features; a replacing
// trace), one item per learning step. The "return" counter is the mean return of the episodes
// finished in the last repetition: both learn, so both must improve on the untrained -4200.


// Environment::step + Agent::step of cfg/pendulum/sarsa_tc.yaml itself, as online_learning runs
// them (without its bookkeeping).
void Core_SarsaLearningStep(benchmark::State& state) {
  ConfigTree tree;
  tree.load_file(GRL_SOURCE_DIR "/cfg/pendulum/sarsa_tc.yaml");
  tree.override_value("experiment/output", "\"\"");
  tree.instantiate();
  auto* env = tree.get<Environment>("experiment/environment");
  auto* agent = tree.get<Agent>("experiment/agent");
  Observation obs;
  Action act;
  double reward = 0, episode_return = 0, returns = 0;
  int terminal = 0, k = 0, episodes = 0;
  env->start(0, &obs);
  agent->start(obs, &act);
  for (auto _ : state) {
    const double tau = env->step(act.v, &obs, &reward, &terminal);
    agent->step(tau, obs, reward, &act);
    episode_return += reward;
    if (++k == kEpisodeSteps) {
      returns += episode_return;
      ++episodes;
      episode_return = 0;
      k = 0;
      env->start(0, &obs);
      agent->start(obs, &act);
    }
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["return"] = episodes > 0 ? returns / episodes : 0;
}
BENCHMARK(Core_SarsaLearningStep);

// The same learning by hand, as an experienced implementer would write it for this one problem:
// the pendulum of Core_PendulumBareLoop, the tile coding of the algorithm facts (B.1) with the
// hash prefix of (phi, omega) shared by the three actions, parameters in an open-addressing
// table (memory grows with the features touched, as the 30 MB target demands) whose slots also
// hold the eligibility, and the replacing trace of the facts (B.3) as a list of the slots with
// eligibility. The previous step's slots are remembered, so Q(s, a) is re-read without hashing.
class BareSarsa {
 public:
  static constexpr int kTilings = 16, kActions = 3;
  static constexpr uint32_t kMemory = 8388608;

  BareSarsa() : slots_(size_t(1) << kSlotBits) {}

  bool ok() const { return used_ * 2 < slots_.size(); }

  // One episode step: acts in state (th, w) after `reward`, learns, returns the action index.
  // first: the episode's first step (no update yet).
  int step(double phi, double omega, double reward, bool first) {
    uint32_t prefix[kTilings];
    hash_prefix(phi, omega, prefix);
    double q[kActions];
    uint32_t next[kActions][kTilings];
    for (int a = 0; a < kActions; ++a) {
      double sum = 0;
      for (int j = 0; j < kTilings; ++j) {
        next[a][j] = locate(finish(prefix[j], kVoltages[a], j));
        sum += slots_[next[a][j]].w;
      }
      q[a] = sum / kTilings;
    }
    int best = 0;
    for (int a = 1; a < kActions; ++a)
      if (q[a] > q[best]) best = a;
    const int chosen = rng_.uniform() < 0.05 ? static_cast<int>(rng_.integer(kActions)) : best;
    if (first) {
      active_.clear();
    } else {
      double prev = 0;
      for (int j = 0; j < kTilings; ++j) prev += slots_[current_[j]].w;
      const double delta = kAlpha * (reward + kGamma * q[chosen] - prev / kTilings);
      for (int j = 0; j < kTilings; ++j) slots_[current_[j]].w += delta;
      // Trace: every older slot gets delta * (gamma lambda)^k and decays; those below the
      // threshold leave the trace.
      const double d = delta * kDecay;
      for (size_t i = 0; i < active_.size();) {
        Slot& s = slots_[active_[i]];
        s.w += d * s.e;
        s.e *= kDecay;
        if (s.e < kThreshold) {
          s.e = 0;
          active_[i] = active_.back();
          active_.pop_back();
        } else {
          ++i;
        }
      }
      // Replacing: the current step's slots get eligibility 1.
      for (int j = 0; j < kTilings; ++j) {
        Slot& s = slots_[current_[j]];
        if (s.e == 0) active_.push_back(current_[j]);
        s.e = 1;
      }
    }
    for (int j = 0; j < kTilings; ++j) current_[j] = next[chosen][j];
    return chosen;
  }

  static constexpr double kVoltages[kActions] = {-3, 0, 3};

 private:
  static constexpr unsigned kSlotBits = 17;
  static constexpr double kAlpha = 0.2, kGamma = 0.97, kDecay = 0.97 * 0.65, kThreshold = 0.0158;
  struct Slot {
    int64_t key = -1;
    double w = 0, e = 0;
  };

  static uint32_t mix(uint32_t h, int32_t c) {
    const uint32_t m = 0x5bd1e995;
    uint32_t k = static_cast<uint32_t>(c) * m;
    k ^= k >> 24;
    k *= m;
    return (h * m) ^ k;
  }
  static int32_t tile(double x, double scale, int j, int i) {
    const int32_t qv = static_cast<int32_t>(std::floor(x * scale));
    const int32_t b = j * (1 + 2 * i);
    int32_t r = (qv - b) % kTilings;
    if (r < 0) r += kTilings;
    return qv - r;
  }
  void hash_prefix(double phi, double omega, uint32_t* h) const {
    for (int j = 0; j < kTilings; ++j) {
      int32_t c0 = tile(phi, kTilings / 0.31415, j, 0) % 320;
      if (c0 < 0) c0 += 320;
      h[j] = mix(mix(449u ^ 4u, c0), tile(omega, kTilings / 3.1415, j, 1));
    }
  }
  static uint32_t finish(uint32_t h, double u, int j) {
    h = mix(mix(h, tile(u, kTilings / 3.0, j, 2)), j);
    h ^= h >> 13;
    h *= 0x5bd1e995;
    h ^= h >> 15;
    return h & (kMemory - 1);
  }
  uint32_t locate(int64_t key) {
    const size_t mask = slots_.size() - 1;
    size_t i = static_cast<size_t>((static_cast<uint64_t>(key) * 0x9E3779B97F4A7C15ULL) >> (64 - kSlotBits));
    while (true) {
      Slot& s = slots_[i];
      if (s.key == key) return static_cast<uint32_t>(i);
      if (s.key < 0) {
        s.key = key;
        s.w = hash_uniform(7, static_cast<uint64_t>(key));
        ++used_;
        return static_cast<uint32_t>(i);
      }
      i = (i + 1) & mask;
    }
  }

  std::vector<Slot> slots_;
  size_t used_ = 0;
  std::vector<uint32_t> active_;
  uint32_t current_[kTilings] = {};
  Rng rng_{1};
};

void Core_SarsaBareLoop(benchmark::State& state) {
  double th = M_PI, w = 0, u = 0, reward = 0, episode_return = 0, returns = 0;
  int k = 0, episodes = 0;
  auto wrap = [](double a) {
    a = std::fmod(a, 2 * M_PI);
    return a < 0 ? a + 2 * M_PI : a;
  };
  auto bare = std::make_unique<BareSarsa>();
  u = BareSarsa::kVoltages[bare->step(wrap(th + M_PI), w, 0, true)];
  for (auto _ : state) {
    bare_pendulum_step(&th, &w, u);
    double a = std::fmod(std::fabs(th), 2 * M_PI);
    if (a > M_PI) a -= 2 * M_PI;
    reward = -5 * a * a - 0.1 * w * w - u * u;
    episode_return += reward;
    u = BareSarsa::kVoltages[bare->step(wrap(th + M_PI), w, reward, false)];
    if (++k == kEpisodeSteps) {
      returns += episode_return;
      ++episodes;
      episode_return = 0;
      k = 0;
      th = M_PI, w = 0;
      u = BareSarsa::kVoltages[bare->step(wrap(th + M_PI), w, 0, true)];
    }
  }
  if (!bare->ok()) state.SkipWithError("the parameter table is more than half full");
  state.SetItemsProcessed(state.iterations());
  state.counters["return"] = episodes > 0 ? returns / episodes : 0;
}
BENCHMARK(Core_SarsaBareLoop);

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
