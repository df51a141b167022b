# Planar bi-rotor: fly from (-0.2, -0.2) to the origin with SARSA(lambda) and tile coding
# (environment facts, section 10). 3x3 differential thrusts in [-0.1, 0.1] N; 3 s episodes.
# Leaving the box |x|, |y| < 1 ends an episode early. The value function starts at zero (the
# rewards are small, a few -0.1 per step, so a [0, 1] initialisation drowns them in noise) and
# alpha is 0.5: with these the greedy flyer stays in the box about 48 of the 60 steps after
# 3,000 episodes (tests/learning/flyer2d_test.cpp), with [0, 1] and 0.2 about 35.
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 1000
  steps: 0
  rate: 0
  test_interval: 10
  output: flyer2d_sarsa
  environment:
    type: environment/modeled
    model:
      type: model/dynamical
      control_step: 0.05
      integration_steps: 5
      dynamics:
        type: dynamics/flyer2d
    task:
      type: task/flyer2d/regulator
      start: [-0.2, -0.2, 0, 0, 0, 0]
      goal: [0, 0, 0, 0, 0, 0]
      stddev: [0.1, 0.1, 0.1, 0, 0, 0]
      q: [1, 1, 1, 0, 0, 0]
      r: [1, 1]
      action_range: 0.2
  agent:
    type: agent/td
    policy:
      type: mapping/policy/value/q
      discretizer:
        type: discretizer/uniform
        min: experiment/environment/task/action_min
        max: experiment/environment/task/action_max
        steps: [3, 3]
      projector:
        type: projector/tile_coding
        tilings: 16
        memory: 67108864
        safe: 1
        resolution: [0.1, 0.1, 0.31415, 1, 1, 3.1415, 1, 1]
      representation:
        type: representation/parameterized/linear
        init_min: [0]
        init_max: [0]
        memory: experiment/agent/policy/projector/memory
        outputs: 1
      sampler:
        type: sampler/epsilon_greedy
        epsilon: [0.05]
    predictor:
      type: predictor/sarsa
      alpha: 0.5
      gamma: 0.97
      lambda: 0.65
      projector: experiment/agent/policy/projector
      representation: experiment/agent/policy/representation
      trace:
        type: trace/enumerated/replacing
  test_agent:
    type: agent/fixed
    policy:
      type: mapping/policy/value/q
      discretizer: experiment/agent/policy/discretizer
      projector: experiment/agent/policy/projector
      representation: experiment/agent/policy/representation
      sampler:
        type: sampler/greedy
