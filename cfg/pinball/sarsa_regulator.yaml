# Pinball regulator (task/pinball/regulator, environment facts, sections 0.5 and 8): bring the
# ball from (0.1, 0.1) around the two blocks to (0.9, 0.9) with a quadratic cost on the
# distance to the goal (q [5, 1, 0, 0], r [0.01, 0.01]), 20 s (400-step) episodes that never end
# early, SARSA(lambda) with tile coding over the 2 x 2 corner accelerations.
# Run it with: grld cfg/pinball/sarsa_regulator.yaml
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 500
  steps: 0
  rate: 0
  test_interval: 10
  output: pinball_sarsa_regulator
  environment:
    type: environment/modeled
    model:
      type: model/pinball
      restitution: 0.5
      radius: 0.01
      maze: 0
    task:
      type: task/pinball/regulator
      start: [0.1, 0.1, 0, 0]
      goal: [0.9, 0.9, 0, 0]
      stddev: [0.01, 0.01, 0, 0]
      q: [5, 1, 0, 0]
      r: [0.01, 0.01]
      function: quadratic
      timeout: 20
  agent:
    type: agent/td
    policy:
      type: mapping/policy/value/q
      discretizer:
        type: discretizer/uniform
        min: experiment/environment/task/action_min
        max: experiment/environment/task/action_max
        steps: [2, 2]
      projector:
        type: projector/tile_coding
        tilings: 16
        memory: 8388608
        safe: 0
        resolution: [0.1, 0.1, 0.1, 0.1, 1, 1]
      representation:
        type: representation/parameterized/linear
        init_min: [0]
        init_max: [1]
        memory: experiment/agent/policy/projector/memory
        outputs: 1
      sampler:
        type: sampler/epsilon_greedy
        epsilon: [0.05]
    predictor:
      type: predictor/sarsa
      alpha: 0.2
      gamma: 0.99
      lambda: 0.8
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
