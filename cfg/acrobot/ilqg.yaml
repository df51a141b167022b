# Acrobot regulator with iLQG (a 100-step trajectory tracked by time-indexed feedback gains): bring the
# swinging acrobot from (0.6, -0.6) rad to rest at the bottom within 5 s with a torque of at most
# 1 Nm on the elbow. (Around the upright goal the task's observation wraps at theta1 = pi, so a
# linearisation there is not meaningful.) Run it with: grld cfg/acrobot/ilqg.yaml
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 1
  test_interval: 0
  output: acrobot_ilqg
  environment:
    type: environment/modeled
    model:
      type: model/dynamical
      control_step: 0.05
      integration_steps: 5
      dynamics:
        type: dynamics/acrobot
    task:
      type: task/acrobot/regulator
      start: [0.6, -0.6, 0, 0]
      goal: [0, 0, 0, 0]
      stddev: [0, 0, 0, 0]
      q: [1, 1, 0, 0]
      r: [0.01]
      timeout: 4.99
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
