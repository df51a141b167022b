// Model-based planning and optimisation costs on the pendulum (true model: RK4, 5 sub-steps per
// 0.03 s control step):
// * MCTS/UCT: one decision of 100 and of 300 search iterations (horizon 100, 3 actions);
// * LQR: one solve (Jacobian, Hessian, Riccati equation, feed-forward);
// * iLQG: a solve of the 100-step horizon at once (no continuation) with 1 and with 10
//   iterations, from 0.5 rad on the regulator (all 10 iterations are accepted steps);
// * CMA-ES: one generation (sample + update) for 10 and 100 parameters;
// * FQI: one rebuild round over 10,000 stored transitions (tile-coded Q, 3 actions).
//
//   build/release/bin/grl_bench --benchmark_filter=Modelbased
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "grl/core/rng.h"
#include "grl/core/tree.h"
#include "grl/observation_models/observation_model.h"
#include "grl/policies/policy.h"
#include "grl/predictors/predictor.h"
#include "grl/solvers/solver.h"
#include "optimizers/cma_es.h"

namespace grl {
namespace {

const char* kPendulum = R"(
model: {type: model/dynamical, control_step: 0.03, integration_steps: 5, dynamics: {type: dynamics/pendulum}}
swingup: {type: task/pendulum/swingup}
regulator: {type: task/pendulum/regulator, q: [1, 0], r: [0.01]}
om: {type: observation_model/fixed, model: model, task: swingup}
rom: {type: observation_model/fixed, model: model, task: regulator}
actions: {type: discretizer/uniform, min: [-3], max: [3], steps: [3]}
)";

std::unique_ptr<ConfigTree> build(const std::string& yaml) {
  auto tree = std::make_unique<ConfigTree>();
  tree->load_string(yaml);
  tree->instantiate();
  return tree;
}

void ModelbasedTreeSearchDecision(benchmark::State& state, const char* type) {
  auto tree = build(std::string(kPendulum) + "policy: {type: " + type +
                    ", model: om, discretizer: actions, horizon: 100, iterations: " + std::to_string(state.range(0)) +
                    "}\n");
  auto* policy = tree->get<Policy>("policy");
  Observation obs;
  obs.v = Vector::Zero(2);
  Action a;
  for (auto _ : state) {
    policy->act(0, obs, &a);  // time 0: a fresh tree every decision
    benchmark::DoNotOptimize(a.v.data());
  }
}
BENCHMARK_CAPTURE(ModelbasedTreeSearchDecision, mcts, "mapping/policy/mcts")->Arg(100)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(ModelbasedTreeSearchDecision, uct, "mapping/policy/uct")->Arg(100)->Arg(300)->Unit(benchmark::kMillisecond);

// Records the gains (the real state feedback policy lives elsewhere).
class Sink : public StateFeedbackPolicy {
 public:
  size_t size() const override { return 0; }
  Vector params() const override { return Vector(); }
  void set_params(const Vector&) override {}
  void set_operating_point(const Vector&, const Vector&, const Matrix& g) override { gains = g; }
  void act(double, const Observation&, Action*) override {}
  Matrix gains;
};

void ModelbasedLqrSolve(benchmark::State& state) {
  auto tree = build(kPendulum);
  Sink sink;
  const TypeInfo& info = Registry::instance().resolve("solver/lqr");
  Configuration c;
  c.set("operating_state", Vector(Vector::Zero(2)));
  c.set("operating_action", Vector(Vector::Zero(1)));
  c.set("model", tree->find("rom"));
  c.set("policy", static_cast<Configurable*>(&sink));
  std::unique_ptr<Configurable> solver = info.create();
  solver->attach(&info, "lqr", "", 0);
  solver->set_configuration(c);
  solver->configure(c);
  Observation obs;
  obs.v = Vector::Zero(2);
  for (auto _ : state) {
    dynamic_cast<Solver*>(solver.get())->solve(obs);
    benchmark::DoNotOptimize(sink.gains.data());
  }
}
BENCHMARK(ModelbasedLqrSolve)->Unit(benchmark::kMicrosecond);

void ModelbasedIlqgSolve(benchmark::State& state) {
  auto tree = build(std::string(kPendulum) + R"(
feedback: {type: mapping/policy/sample_feedback, output_min: [-3], output_max: [3]}
ilqg: {type: solver/ilqg, horizon: 100, continuation: 0, iterations: )" + std::to_string(state.range(0)) +
                    R"(, action_min: [-3], action_max: [3], model: rom, policy: feedback}
)");
  auto* solver = tree->get<Solver>("ilqg");
  Observation obs;
  obs.v = Vector::Constant(2, 0);
  obs.v[0] = 0.5;
  for (auto _ : state) solver->solve(obs);
  state.counters["iterations"] = static_cast<double>(state.range(0));
}
BENCHMARK(ModelbasedIlqgSolve)->Arg(1)->Arg(10)->Unit(benchmark::kMillisecond);

void ModelbasedCmaGeneration(benchmark::State& state) {
  const Eigen::Index n = state.range(0);
  CmaEs cma(Vector::Ones(n), Vector::Constant(1, 0.5));
  Rng rng(1);
  std::vector<double> fitness(static_cast<size_t>(cma.lambda()));
  for (auto _ : state) {
    const std::vector<Vector>& pop = cma.sample(rng);
    for (size_t i = 0; i < pop.size(); ++i) fitness[i] = pop[i].squaredNorm();
    cma.update(fitness);
  }
  state.counters["lambda"] = cma.lambda();
}
BENCHMARK(ModelbasedCmaGeneration)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);

void ModelbasedFqiRound(benchmark::State& state) {
  auto tree = build(std::string(kPendulum) + R"(
pair: {type: projector/tile_coding, tilings: 16, memory: 8388608, resolution: [0.31415, 3.1415, 3], wrapping: [6.283, 0, 0]}
q: {type: representation/parameterized/linear, init_min: [0], init_max: [0], memory: 8388608}
fqi: {type: predictor/fqi, iterations: 1, reset_strategy: never, macro_batch_size: 1, discretizer: actions, projector: pair, representation: q}
)");
  auto* fqi = tree->get<Predictor>("fqi");
  auto* om = tree->get<ObservationModel>("om");
  Rng rng(3);
  Transition t;
  Observation obs, next;
  for (int i = 0; i < 10000; ++i) {
    obs.v = Vector(2);
    obs.v << rng.uniform(0, 6.28), rng.uniform(-10, 10);
    t.prev_obs = obs.v;
    t.prev_action = Vector::Constant(1, -3 + 3 * static_cast<double>(rng.integer(3)));
    int terminal = 0;
    t.tau = om->step(obs, t.prev_action, &next, &t.reward, &terminal);
    t.obs = next.v;
    t.action = t.prev_action;
    fqi->update(t);
  }
  for (auto _ : state) fqi->finalize();  // one round: 10,000 targets (3 reads each) and writes
  state.SetItemsProcessed(state.iterations() * 10000);
}
BENCHMARK(ModelbasedFqiRound)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace grl
