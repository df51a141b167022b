seed: 0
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
      randomization: 0
    discrete_time: 1
  agent:
    type: agent/fixed
    policy:
      type: mapping/policy/random
      output_min: [-3]
      output_max: [3]
  run_offset: 0
  steps: 0
  rate: 0
  test_trials: 1
  load_file: ""
  save_every: never
