# Windy gridworld (Sutton & Barto, example 6.5) with tabular SARSA: projector/grid/index gives
# one feature per cell and action (10 x 7 x 4 grid points over (X, Y, a)), alpha 0.1, epsilon 0.1, gamma 1, lambda 0. Every episode is
# reported (no test episodes); the episode reward is minus the number of steps to the goal.
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 200
  steps: 0
  rate: 0
  test_interval: -1
  output: windy_sarsa
  environment:
    type: environment/modeled
    model:
      type: model/windy
    task:
      type: task/windy/movement
  agent:
    type: agent/td
    policy:
      type: mapping/policy/value/q
      discretizer:
        type: discretizer/uniform
        min: experiment/environment/task/action_min
        max: experiment/environment/task/action_max
        steps: [4]
      projector:
        type: projector/grid/index
        discretizer:
          type: discretizer/uniform
          min: [0, 0, 0]
          max: [9, 6, 3]
          steps: [10, 7, 4]
      representation:
        type: representation/parameterized/linear
        init_min: [0]
        init_max: [1]
        memory: experiment/agent/policy/projector/memory
        outputs: 1
      sampler:
        type: sampler/epsilon_greedy
        epsilon: [0.1]
    predictor:
      type: predictor/sarsa
      alpha: 0.1
      gamma: 1.0
      lambda: 0.0
      projector: experiment/agent/policy/projector
      representation: experiment/agent/policy/representation
      trace:
        type: trace/enumerated/replacing
