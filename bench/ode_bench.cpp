// environment/ode stepping (addons/ode): ns per control step of the shipped scenes, next to the
// same systems as environment/modeled (RK4) and, for the pendulum, a bare ODE loop with the same
// body, hinge and DC-motor torque, so the cost of the scene machinery (expressions, sensors,
// actuators, contact pass) is visible. Benchmarks report "skipped" when the add-on is not built.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "grl/core/configurable.h"
#include "grl/core/tree.h"
#include "grl/environments/environment.h"

#ifdef GRL_BENCH_BARE_ODE  // defined by bench/CMakeLists.txt when the ode add-on is enabled
#include <ode/ode.h>
#endif

namespace {

std::unique_ptr<grl::ConfigTree> build(const std::string& yaml) {
  auto tree = std::make_unique<grl::ConfigTree>();
  tree->load_string(yaml, "bench.yaml");
  tree->instantiate();
  return tree;
}

// Steps an environment with a fixed alternating action, restarting episodes as they end.
void run_environment(benchmark::State& state, const std::string& yaml, double amplitude) {
  if (grl::Registry::instance().find("environment/ode") == nullptr) {
    state.SkipWithError("the ode add-on is not built");
    return;
  }
  auto tree = build(yaml);
  grl::Environment* env = tree->get<grl::Environment>("environment");
  grl::Observation obs;
  env->start(0, &obs);
  grl::Vector action = grl::Vector::Constant(1, amplitude);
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

void BM_OdePendulumScene(benchmark::State& state) {
  run_environment(state, "environment:\n  type: environment/ode\n  xml: pendulum.xml\n", 3);
}
BENCHMARK(BM_OdePendulumScene);

void BM_OdeCartPoleScene(benchmark::State& state) {
  run_environment(state, "environment:\n  type: environment/ode\n  xml: cart_pole.xml\n", 5);
}
BENCHMARK(BM_OdeCartPoleScene);

void BM_ModeledPendulumRk4(benchmark::State& state) {
  run_environment(state, R"(
environment:
  type: environment/modeled
  model:
    type: model/dynamical
    control_step: 0.03
    integration_steps: 5
    dynamics:
      type: dynamics/pendulum
  task:
    type: task/pendulum/swingup
)",
                  3);
}
BENCHMARK(BM_ModeledPendulumRk4);

#ifdef GRL_BENCH_BARE_ODE
// The pendulum scene's physics written directly against ODE: one body on a world hinge, gravity,
// the DC-motor torque (K/R) u - (K^2/R + b) w applied before each of the 120 sub-steps.
void BM_BareOdePendulum(benchmark::State& state) {
  const double J = 0.000191, m = 0.055, l = 0.042, b = 0.000003, K = 0.0536, R = 9.5;
  dInitODE2(0);
  dAllocateODEDataForThread(dAllocateMaskAll);
  dWorldID world = dWorldCreate();
  dWorldSetGravity(world, 0, 0, -9.81);
  dWorldSetCFM(world, 0);
  dBodyID pole = dBodyCreate(world);
  dMass mass;
  const double ic = J - m * l * l;
  dMassSetParameters(&mass, m, 0, 0, 0, ic, ic, ic, 0, 0, 0);
  dBodySetMass(pole, &mass);
  dJointID hinge = dJointCreateHinge(world, nullptr);
  dJointAttach(hinge, pole, nullptr);
  dJointSetHingeAnchor(hinge, 0, 0, l);
  dJointSetHingeAxis(hinge, 0, 1, 0);
  const int substeps = 120;
  const double h = 0.03 / substeps;
  double u = 3;
  int64_t n = 0;
  for (auto _ : state) {
    if (++n % 20 == 0) u = -u;
    for (int i = 0; i < substeps; ++i) {
      const double w = dJointGetHingeAngleRate(hinge);
      dJointAddHingeTorque(hinge, (K / R) * u - (K * K / R + b) * w);
      dWorldStep(world, h);
    }
    benchmark::DoNotOptimize(dJointGetHingeAngle(hinge));
  }
  state.SetItemsProcessed(state.iterations());
  dWorldDestroy(world);
}
BENCHMARK(BM_BareOdePendulum);
#endif

}  // namespace
