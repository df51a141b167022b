# Cart-double-pole regulator (task/cart_double_pole/regulator) with LQR around both poles
# upright at the centre of the track, from a displaced start with the poles bent in opposite
# directions. The solver linearises the model numerically (observation_model/fixed).
# Run it with: grld cfg/cart_double_pole/lqr.yaml
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 1
  test_interval: 0
  output: cart_double_pole_lqr
  environment:
    type: environment/modeled
    model:
      type: model/dynamical
      control_step: 0.05
      integration_steps: 5
      dynamics:
        type: dynamics/cart_double_pole
    task:
      type: task/cart_double_pole/regulator
      start: [0.2, 0.05, -0.05, 0, 0, 0]
      goal: [0, 0, 0, 0, 0, 0]
      stddev: [0.01, 0.01, 0.01, 0, 0, 0]
      q: [1, 1, 1, 0, 0, 0]
      r: [0.01]
      timeout: 9.99
  agent:
    type: agent/solver
    interval: 1
    policy:
      type: mapping/policy/parameterized/state_feedback
      operating_state: [0, 0, 0, 0, 0, 0]
      operating_action: [0]
      gains: [0, 0, 0, 0, 0, 0]
      output_min: experiment/environment/task/action_min
      output_max: experiment/environment/task/action_max
    solver:
      type: solver/lqr
      operating_state: [0, 0, 0, 0, 0, 0]
      operating_action: [0]
      model:
        type: observation_model/fixed
        jacobian_step: 0.001
        model: experiment/environment/model
        task: experiment/environment/task
      policy: experiment/agent/policy
  test_agent: experiment/agent
