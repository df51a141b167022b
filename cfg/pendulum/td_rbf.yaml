# Policy evaluation on the pendulum: TD(lambda) learns the state values of a fixed policy (the
# passive one, 0 V) from episodes that start anywhere on the circle, with a grid of triangular
# radial basis functions. The learned V(s) approximates the discounted return of the policy from s.
# The trace is accumulating, as in textbook TD(lambda) with RBF features.
# Run it with: grld cfg/pendulum/td_rbf.yaml
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 1000
  steps: 0
  rate: 0
  test_interval: -1
  output: pendulum_td_rbf
  environment:
    type: environment/modeled
    model:
      type: model/dynamical
      control_step: 0.03
      integration_steps: 5
      dynamics:
        type: dynamics/pendulum
    task:
      type: task/pendulum/swingup
      timeout: 2.99
      randomization: 1
  agent:
    type: agent/td
    policy:
      type: mapping/policy/action
      sigma: [0]
      output_min: experiment/environment/task/action_min
      output_max: experiment/environment/task/action_max
      projector:
        type: projector/tile_coding
        tilings: 1
        memory: 1
        resolution: [6.283, 75.4]
        wrapping: [6.283, 0]
      representation:
        type: representation/parameterized/linear
        init_min: [0]
        init_max: [0]
        memory: 1
        outputs: experiment/environment/task/action_dims
    predictor:
      type: predictor/td
      alpha: 0.2
      gamma: 0.97
      lambda: 0.9
      projector:
        type: projector/rbf
        input_min: experiment/environment/task/observation_min
        input_max: experiment/environment/task/observation_max
        steps: [25, 25]
      representation:
        type: representation/parameterized/linear
        init_min: [0]
        init_max: [0]
        memory: experiment/agent/predictor/projector/memory
        outputs: 1
      trace:
        type: trace/enumerated/accumulating
