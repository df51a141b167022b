# Pendulum regulator with iLQG: a 100-step trajectory from the episode's first observation is
# optimised through the fixed observation model and tracked by the time-indexed feedback gains
# of the sample feedback policy. Run it with: grld cfg/pendulum/ilqg.yaml
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 1
  test_interval: 0
  output: pendulum_ilqg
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
      start: [1, 0]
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
      type: mapping/policy/sample_feedback
      output_min: experiment/environment/task/action_min
      output_max: experiment/environment/task/action_max
    solver:
      type: solver/ilqg
      horizon: 100
      iterations: 100
      mean: [0]
      stddev: [0]
      regularization: state
      model:
        type: observation_model/fixed
        jacobian_step: 0.001
        model: experiment/environment/model
        task: experiment/environment/task
      policy: experiment/agent/policy
  test_agent: experiment/agent
