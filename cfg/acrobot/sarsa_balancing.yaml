# Acrobot balancing around the upright position with SARSA(lambda) and tile coding
# (environment facts, section 4). Reward 1 per step until |theta1 - pi| or |theta2| exceeds
# 12 degrees (absorbing); 20 s episodes of 0.05 s steps.
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 500
  steps: 0
  rate: 0
  test_interval: 10
  output: acrobot_sarsa_balancing
  environment:
    type: environment/modeled
    model:
      type: model/dynamical
      control_step: 0.05
      integration_steps: 5
      dynamics:
        type: dynamics/acrobot
    task:
      type: task/acrobot/balancing
  agent:
    type: agent/td
    policy:
      type: mapping/policy/value/q
      discretizer:
        type: discretizer/uniform
        min: experiment/environment/task/action_min
        max: experiment/environment/task/action_max
        steps: [3]
      projector:
        type: projector/tile_coding
        tilings: 16
        memory: 8388608
        safe: 0
        resolution: [0.05, 0.05, 0.15, 0.3, 1]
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
