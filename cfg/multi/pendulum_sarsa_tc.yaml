# Four replicates of the reference pendulum SARSA(lambda) experiment (cfg/pendulum/sarsa_tc.yaml)
# in parallel threads. Instance i is exactly `grld -s <seed + i> cfg/pendulum/sarsa_tc.yaml`;
# its files are pendulum_sarsa_tc-0@i.txt and pendulum_sarsa_tc@i.yaml.
# Run it with: grld -s 1 cfg/multi/pendulum_sarsa_tc.yaml
experiment:
  type: experiment/multi
  instances: 4
  threads: 0
  experiment:
    type: experiment/online_learning
    runs: 1
    trials: 2000
    steps: 0
    rate: 0
    test_interval: 10
    output: pendulum_sarsa_tc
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
    agent:
      type: agent/td
      policy:
        type: mapping/policy/value/q
        discretizer:
          type: discretizer/uniform
          min: experiment/experiment/environment/task/action_min
          max: experiment/experiment/environment/task/action_max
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
          memory: experiment/experiment/agent/policy/projector/memory
          outputs: 1
        sampler:
          type: sampler/epsilon_greedy
          epsilon: [0.05]
      predictor:
        type: predictor/sarsa
        alpha: 0.2
        gamma: 0.97
        lambda: 0.65
        projector: experiment/experiment/agent/policy/projector
        representation: experiment/experiment/agent/policy/representation
        trace:
          type: trace/enumerated/replacing
    test_agent:
      type: agent/fixed
      policy:
        type: mapping/policy/value/q
        discretizer: experiment/experiment/agent/policy/discretizer
        projector: experiment/experiment/agent/policy/projector
        representation: experiment/experiment/agent/policy/representation
        sampler:
          type: sampler/greedy
