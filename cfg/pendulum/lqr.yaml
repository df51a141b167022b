# Pendulum regulator with LQR: the fixed observation model is linearised around the upright
# state, the Riccati solution gives the state feedback gains. Every episode is a test episode from
# the configured start [0.1, 0]. Run it with: grld cfg/pendulum/lqr.yaml
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 1
  test_interval: 0
  output: pendulum_lqr
  environment:
    type: environment/modeled
    model:
      type: model/dynamical
      control_step: 0.03
      integration_steps: 5
      dynamics:
        type: dynamics/pendulum
    task:
      type: task/pendulum/regulator
      start: [0.1, 0]
      goal: [0, 0]
      stddev: [0.1, 0]
      q: [1, 0]
      r: [0.01]
      function: quadratic
      timeout: 3
  agent:
    type: agent/solver
    interval: 1
    policy:
      type: mapping/policy/parameterized/state_feedback
      operating_state: [0, 0]
      operating_action: [0]
      gains: [0, 0]
      output_min: experiment/environment/task/action_min
      output_max: experiment/environment/task/action_max
    solver:
      type: solver/lqr
      operating_state: [0, 0]
      operating_action: [0]
      model:
        type: observation_model/fixed
        jacobian_step: 0.001
        model: experiment/environment/model
        task: experiment/environment/task
      policy: experiment/agent/policy
  test_agent: experiment/agent
