# Pinball: steer a ball around two blocks to (0.9, 0.9) with SARSA(lambda) and tile coding
# (environment facts, section 8), with the reference's softmax exploration (tau 0.5).
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 1000
  steps: 0
  rate: 0
  test_interval: 10
  output: pinball_sarsa
  environment:
    type: environment/modeled
    model:
      type: model/pinball
      restitution: 0.5
      radius: 0.01
      maze: 0
    task:
      type: task/pinball/movement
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
        type: sampler/softmax
        tau: 0.5
    predictor:
      type: predictor/sarsa
      alpha: 0.8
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
