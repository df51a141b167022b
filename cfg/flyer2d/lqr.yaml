# Planar bi-rotor regulator with LQR: linearised around hovering at the origin (the feed-forward
# thrust that cancels gravity is found by the solver), from the configured start (-0.2, -0.2).
# Run it with: grld cfg/flyer2d/lqr.yaml
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 1
  test_interval: 0
  output: flyer2d_lqr
  environment:
    type: environment/modeled
    model:
      type: model/dynamical
      control_step: 0.05
      integration_steps: 5
      dynamics:
        type: dynamics/flyer2d
    task:
      type: task/flyer2d/regulator
      start: [-0.2, -0.2, 0, 0, 0, 0]
      goal: [0, 0, 0, 0, 0, 0]
      stddev: [0.1, 0.1, 0.1, 0, 0, 0]
      q: [1, 1, 1, 0, 0, 0]
      r: [0.01, 0.01]
      action_range: 1
  agent:
    type: agent/solver
    interval: 1
    policy:
      type: mapping/policy/parameterized/state_feedback
      operating_state: [0, 0, 0, 0, 0, 0]
      operating_action: [0, 0]
      gains: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      output_min: experiment/environment/task/action_min
      output_max: experiment/environment/task/action_max
    solver:
      type: solver/lqr
      operating_state: [0, 0, 0, 0, 0, 0]
      operating_action: [0, 0]
      model:
        type: observation_model/fixed
        jacobian_step: 0.001
        model: experiment/environment/model
        task: experiment/environment/task
      policy: experiment/agent/policy
  test_agent: experiment/agent
