# Cart-double-pole balancing with a continuous actor-critic (predictor/ac/action) and tile coding:
# a TD(lambda) state-value critic and an actor u(s) for the force, explored with Gaussian noise.
# 100-step episodes (timeout 4.99 s at 0.05 s per step) with at most 6.2 reward per step.
# Run it with: grld cfg/cart_double_pole/ac_tc.yaml
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 2500
  steps: 0
  rate: 0
  test_interval: 10
  output: cart_double_pole_ac_tc
  environment:
    type: environment/modeled
    model:
      type: model/dynamical
      control_step: 0.05
      integration_steps: 5
      dynamics:
        type: dynamics/cart_double_pole
    task:
      type: task/cart_double_pole/balancing
      timeout: 4.99
  agent:
    type: agent/td
    policy:
      type: mapping/policy/action
      sigma: [4]
      output_min: experiment/environment/task/action_min
      output_max: experiment/environment/task/action_max
      projector:
        type: projector/tile_coding
        tilings: 16
        memory: 67108864
        safe: 0
        resolution: [2.5, 0.0785375, 0.0785375, 2.5, 0.785375, 0.785375]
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
      gamma: 0.99
      lambda: 0.92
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
