# The reference experiment (sarsa_tc.yaml) with noisy sensors and actuator: environment/pre/noise
# adds Gaussian noise of standard deviation 0.01 rad and 0.1 rad/s to every observation and
# 0.2 V to every applied voltage. The model's exporter/csv writes every transition of the greedy
# test episodes (true state, the observation before the sensor noise, the noisy voltage the model
# applied, reward) to
# pendulum_sarsa_tc_noisy_transitions-test-<run>.csv. Run it with:
#   grld cfg/pendulum/sarsa_tc_noisy.yaml
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 2000
  steps: 0
  rate: 0
  test_interval: 10
  output: pendulum_sarsa_tc_noisy
  environment:
    type: environment/pre/noise
    sensor_noise: [0.01, 0.1]
    actuator_noise: [0.2]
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
      exporter:
        type: exporter/csv
        file: pendulum_sarsa_tc_noisy_transitions
        fields: time, state, observation, action, reward, terminal
        style: line
        variant: test
        enabled: 1
  agent:
    type: agent/td
    policy:
      type: mapping/policy/value/q
      discretizer:
        type: discretizer/uniform
        min: experiment/environment/environment/task/action_min
        max: experiment/environment/environment/task/action_max
        steps: [3]
      projector:
        type: projector/tile_coding
        tilings: 16
        memory: 8388608
        safe: 0
        resolution: [0.31415, 3.1415, 3]
        wrapping: [6.283, 0, 0]
      representation:
        type: representation/parameterized/linear
        init_min: [0]
        init_max: [1]
        memory: experiment/agent/policy/projector/memory
        outputs: 1
      sampler:
        type: sampler/epsilon_greedy
        epsilon: [0.05]
    predictor:
      type: predictor/sarsa
      alpha: 0.2
      gamma: 0.97
      lambda: 0.65
      projector: experiment/agent/policy/projector
      representation: experiment/agent/policy/representation
      trace:
        type: trace/enumerated/replacing
  test_agent:
    type: agent/fixed
    policy:
      type: mapping/policy/value/q
      discretizer: experiment/agent/policy/discretizer
      projector: experiment/agent/policy/projector
      representation: experiment/agent/policy/representation
      sampler:
        type: sampler/greedy
