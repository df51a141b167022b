# Mountain world: drive a car across a random 2-D terrain to (0.9, 0.9) with SARSA(lambda) and
# tile coding (environment facts, section 5). 3x3 actions; square-root cost; 20 s episodes.
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 1000
  steps: 0
  rate: 0
  test_interval: 10
  output: mountain_sarsa
  environment:
    type: environment/modeled
    model:
      type: model/dynamical
      control_step: 0.05
      integration_steps: 5
      dynamics:
        type: dynamics/mountain
        mass: 2
        gravity: 1
        friction: 0.5
        stiffness: 1000
        map:
          type: mapping/puddle
          seed: 3
          smoothing: 0.08
          steepness: 2
    task:
      type: task/mountain/regulator
      start: [0.1, 0.1, 0, 0]
      goal: [0.9, 0.9, 0, 0]
      stddev: [0.1, 0.1, 0, 0]
      q: [1, 1, 0, 0]
      r: [0.01, 0.01]
      function: sqrt
      smoothing: 0.01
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
        memory: 8388608
        safe: 1
        resolution: [0.1, 0.1, 0.5, 0.5, 1, 1]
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
      alpha: 0.5
      gamma: 0.99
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
