# Cart-double-pole swing-up (task/cart_double_pole/swingup, the intended task; the reference's
# version cannot run, see docs/environments.md) with SARSA(lambda) and tile coding: both poles
# start hanging down, the reward is -2x^2 - 0.1xd^2 - a1^2 - 0.1w1^2 - a2^2 - 0.1w2^2 on the
# previous state (a = distance from upright), leaving |x| <= 2.4 ends the episode with -10000.
# 3 forces {-20, 0, 20} N; 200 steps of 0.05 s per episode.
# Run it with: grld cfg/cart_double_pole/sarsa_swingup.yaml
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 1000
  steps: 0
  rate: 0
  test_interval: 10
  output: cart_double_pole_sarsa_swingup
  environment:
    type: environment/modeled
    model:
      type: model/dynamical
      control_step: 0.05
      integration_steps: 5
      dynamics:
        type: dynamics/cart_double_pole
    task:
      type: task/cart_double_pole/swingup
      timeout: 9.99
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
        memory: 67108864
        safe: 0
        resolution: [2.5, 0.157075, 0.157075, 2.5, 1.57075, 1.57075, 20]
        wrapping: [0, 6.283, 6.283, 0, 0, 0, 0]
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
