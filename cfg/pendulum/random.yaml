# Pendulum swing-up under a uniformly random policy: a baseline, and the stepping benchmark.
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 1000
  test_interval: -1
  output: pendulum_random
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
  agent:
    type: agent/fixed
    policy:
      type: mapping/policy/random
      output_min: experiment/environment/task/action_min
      output_max: experiment/environment/task/action_max
