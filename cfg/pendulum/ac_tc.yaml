# Pendulum swing-up with a continuous actor-critic (predictor/ac/action) and tile coding: a TD(lambda)
# state-value critic and an actor u(s) that moves towards executed actions in proportion to the TD
# error; exploration by Gaussian noise of 1 V. Run it with: grld cfg/pendulum/ac_tc.yaml
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 2000
  steps: 0
  rate: 0
  test_interval: 10
  output: pendulum_ac_tc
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
      randomization: 0
  agent:
    type: agent/td
    policy:
      type: mapping/policy/action
      sigma: [1]
      output_min: experiment/environment/task/action_min
      output_max: experiment/environment/task/action_max
      projector:
        type: projector/tile_coding
        tilings: 16
        memory: 8388608
        safe: 0
        resolution: [0.31415, 3.1415]
        wrapping: [6.283, 0]
      representation:
        type: representation/parameterized/linear
        init_min: [0]
        init_max: [0]
        memory: experiment/agent/policy/projector/memory
        outputs: experiment/environment/task/action_dims
        output_min: experiment/environment/task/action_min
        output_max: experiment/environment/task/action_max
        limit: 1
    predictor:
      type: predictor/ac/action
      alpha: 0.2
      beta: 0.01
      gamma: 0.97
      lambda: 0.65
      update_method: proportional
      critic_projector: experiment/agent/policy/projector
      critic_representation:
        type: representation/parameterized/linear
        init_min: [0]
        init_max: [1]
        memory: experiment/agent/policy/projector/memory
        outputs: 1
      critic_trace:
        type: trace/enumerated/replacing
      actor_projector: experiment/agent/policy/projector
      actor_representation: experiment/agent/policy/representation
  test_agent:
    type: agent/fixed
    policy:
      type: mapping/policy/action
      sigma: [0]
      output_min: experiment/environment/task/action_min
      output_max: experiment/environment/task/action_max
      projector: experiment/agent/policy/projector
      representation: experiment/agent/policy/representation
