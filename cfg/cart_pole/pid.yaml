# Cart-pole balancing with a fixed PID (state-feedback) controller: F = -(p . [x, theta, xd, omega])
# with p = [-5, -50, -3, -5] (proportional gains on the velocities instead of D gains), clipped to
# the task's +-15 N. Every episode is a test episode (test_interval 0); each balances the pole for
# the whole 200 steps (9.99 s) from the task's random start (theta in [-0.05, 0.05] rad), with a
# return of about 199 of at most 200.
# Run it with: grld cfg/cart_pole/pid.yaml
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 10
  test_interval: 0
  output: cart_pole_pid
  environment:
    type: environment/modeled
    model:
      type: model/dynamical
      control_step: 0.05
      integration_steps: 5
      dynamics:
        type: dynamics/cart_pole
    task:
      type: task/cart_pole/balancing
      timeout: 9.99
  agent:
    type: agent/fixed
    policy:
      type: mapping/policy/parameterized/pid
      setpoint: [0, 0, 0, 0]
      outputs: experiment/environment/task/action_dims
      p: [-5, -50, -3, -5]
      i: [0, 0, 0, 0]
      d: [0, 0, 0, 0]
      action_min: experiment/environment/task/action_min
      action_max: experiment/environment/task/action_max
  test_agent: experiment/agent
