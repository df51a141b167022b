# Three-segment swimmer: swim the nose towards the origin (task/swimmer/reaching) with
# SARSA(lambda) and tile coding over the 9-D observation and 2 joint torques in {-5, 0, 5}
# (environment facts, section 11). The swimmer starts 15 m away; 20 s episodes.
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 500
  steps: 0
  rate: 0
  test_interval: 10
  output: swimmer_sarsa
  environment:
    type: environment/modeled
    model:
      type: model/dynamical
      control_step: 0.05
      integration_steps: 5
      dynamics:
        type: dynamics/swimmer
        segments: 3
    task:
      type: task/swimmer/reaching
      segments: 3
      timeout: 20
      randomization: 0.1
      cx: 1
      cu: 0.01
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
        safe: 0
        resolution: [8, 8, 1.5, 1.5, 1, 1, 3, 3, 3, 5, 5]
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
