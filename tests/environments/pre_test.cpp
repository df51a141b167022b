// environment/pre/noise and environment/pre/shaping.
#include <cmath>

#include "environments/env_test_util.h"
#include "grl/policies/policy.h"

namespace grl::testing {
namespace {

const char* kInner =
    "  environment:\n    type: environment/modeled\n    model:\n      type: model/windy\n"
    "    task:\n      type: task/windy/movement\n";

TEST(NoiseEnvironment, ZeroNoiseIsTransparentAndNoiseHasTheRequestedSpread) {
  auto tree =
      build(std::string("plain:\n  type: environment/pre/noise\n") + kInner +
                "noisy:\n  type: environment/pre/noise\n  sensor_noise: [0.5, 0.1]\n" + kInner,
            3);
  auto* plain = tree->get<Environment>("plain");
  auto* noisy = tree->get<Environment>("noisy");
  Observation obs;
  plain->start(0, &obs);
  EXPECT_TRUE(obs.v.isApprox(constant({0, 3})));
  double sum0 = 0, sq0 = 0, sq1 = 0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    noisy->start(0, &obs);
    sum0 += obs.v[0];
    sq0 += obs.v[0] * obs.v[0];
    sq1 += (obs.v[1] - 3) * (obs.v[1] - 3);
  }
  EXPECT_NEAR(sum0 / n, 0, 0.05);
  EXPECT_NEAR(std::sqrt(sq0 / n), 0.5, 0.03);
  EXPECT_NEAR(std::sqrt(sq1 / n), 0.1, 0.006);
  EXPECT_NE(build_error(std::string("bad:\n  type: environment/pre/noise\n  sensor_noise: [-1]\n") +
                        kInner),
            "");
}

TEST(NoiseEnvironment, ActuatorNoiseChangesTheAppliedAction) {
  // Windy truncates the action: with action 2.5 (right) and noise 10, some steps go elsewhere.
  auto tree = build(
      std::string("noisy:\n  type: environment/pre/noise\n  actuator_noise: [10]\n") + kInner, 1);
  auto* env = tree->get<Environment>("noisy");
  Observation obs;
  int not_right = 0;
  for (int k = 0; k < 200; ++k) {
    env->start(0, &obs);
    double r;
    int t;
    env->step(constant({2.5}), &obs, &r, &t);
    if (obs.v[0] != 1) ++not_right;
  }
  EXPECT_GT(not_right, 50);
}

TEST(ShapingEnvironment, AddsDiscountedPotentialDifference) {
  // The potential is a height map read at the observation (clamped to the unit square); the
  // test recomputes it through the mapping.
  auto tree = build(
      "map:\n  type: mapping/puddle\n  seed: 2\n"
      "shaped:\n  type: environment/pre/shaping\n  gamma: 0.9\n  shaping_function: map\n" +
      std::string(kInner));
  auto* env = tree->get<Environment>("shaped");
  auto* phi = tree->get<Mapping>("map");
  Observation obs;
  env->start(0, &obs);
  Vector out;
  Vector prev = obs.v;
  double r;
  int t;
  env->step(constant({0}), &obs, &r, &t);  // up: (0, 3) -> (0, 4)
  EXPECT_TRUE(obs.v.isApprox(constant({0, 4})));
  const double want = -1 + 0.9 * phi->read(obs.v, &out) - phi->read(prev, &out);
  EXPECT_NEAR(r, want, 1e-12);
}

TEST(ShapingEnvironment, AbsorbingStatesHaveZeroPotential) {
  auto tree = build(
      "map:\n  type: mapping/puddle\n  seed: 2\n"
      "shaped:\n  type: environment/pre/shaping\n  gamma: 1\n  shaping_function: map\n" +
      std::string(kInner));
  auto* env = tree->get<Environment>("shaped");
  auto* phi = tree->get<Mapping>("map");
  const int plan[] = {2, 2, 2, 2, 2, 2, 2, 2, 2, 1, 1, 1, 1, 3, 3};
  Observation obs;
  env->start(0, &obs);
  double total = 0, r = 0;
  int t = 0;
  Vector out;
  const double phi0 = phi->read(obs.v, &out);
  for (int a : plan) {
    env->step(constant({double(a)}), &obs, &r, &t);
    total += r;
  }
  EXPECT_EQ(t, kAbsorbing);
  // With gamma 1 the shaping telescopes to -Phi(start).
  EXPECT_NEAR(total, -15 - phi0, 1e-12);
}

}  // namespace
}  // namespace grl::testing
