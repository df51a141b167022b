// YAML pieces shared by the interoperability tests.
#pragma once

#include <string>

namespace grl::testing {

// The pendulum swing-up environment of cfg/pendulum/sarsa_tc.yaml (deterministic start).
inline std::string pendulum_yaml(const std::string& indent) {
  const std::string i = indent;
  return i + "type: environment/modeled\n" + i + "model:\n" + i + "  type: model/dynamical\n" + i +
         "  control_step: 0.03\n" + i + "  integration_steps: 5\n" + i + "  dynamics:\n" + i +
         "    type: dynamics/pendulum\n" + i + "task:\n" + i + "  type: task/pendulum/swingup\n" + i +
         "  timeout: 2.99\n" + i + "  randomization: 0\n";
}

// SARSA(lambda) with tile coding as in cfg/pendulum/sarsa_tc.yaml (smaller memory); `at` is the
// agent's own path, for the internal references.
inline std::string sarsa_yaml(const std::string& indent, const std::string& at) {
  const std::string i = indent;
  return i + "type: agent/td\n" + i + "policy:\n" + i + "  type: mapping/policy/value/q\n" + i +
         "  discretizer:\n" + i + "    type: discretizer/uniform\n" + i + "    min: [-3]\n" + i +
         "    max: [3]\n" + i + "    steps: [3]\n" + i + "  projector:\n" + i +
         "    type: projector/tile_coding\n" + i + "    tilings: 16\n" + i + "    memory: 1048576\n" + i +
         "    safe: 0\n" + i + "    resolution: [0.31415, 3.1415, 3]\n" + i + "    wrapping: [6.283, 0, 0]\n" +
         i + "  representation:\n" + i + "    type: representation/parameterized/linear\n" + i +
         "    init_min: [0]\n" + i + "    init_max: [1]\n" + i + "    memory: 1048576\n" + i +
         "    outputs: 1\n" + i + "  sampler:\n" + i + "    type: sampler/epsilon_greedy\n" + i +
         "    epsilon: [0.05]\n" + i + "predictor:\n" + i + "  type: predictor/sarsa\n" + i + "  alpha: 0.2\n" +
         i + "  gamma: 0.97\n" + i + "  lambda: 0.65\n" + i + "  projector: " + at + "/policy/projector\n" + i +
         "  representation: " + at + "/policy/representation\n" + i + "  trace:\n" + i +
         "    type: trace/enumerated/replacing\n";
}

}  // namespace grl::testing
