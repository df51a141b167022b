# Pendulum swing-up with Greedy-GQ (Maei et al. 2010) and tile coding: off-policy gradient-TD
# control. The representation has two outputs: the action values and the secondary weights.
# Run it with: grld cfg/pendulum/ggq_tc.yaml
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 2000
  steps: 0
  rate: 0
  test_interval: 10
  output: pendulum_ggq_tc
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
        min: experiment/environment/task/action_min
        max: experiment/environment/task/action_max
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
        init_min: [0, 0]
        init_max: [1, 0]
        memory: experiment/agent/policy/projector/memory
        outputs: 2
      sampler:
        type: sampler/epsilon_greedy
        epsilon: [0.05]
    predictor:
      type: predictor/ggq
      alpha: 0.2
      eta: 0.1
      gamma: 0.97
      projector: experiment/agent/policy/projector
      representation: experiment/agent/policy/representation
      policy:
        type: mapping/policy/value/q
        discretizer: experiment/agent/policy/discretizer
        projector: experiment/agent/policy/projector
        representation: experiment/agent/policy/representation
        sampler:
          type: sampler/greedy
  test_agent:
    type: agent/fixed
    policy:
      type: mapping/policy/value/q
      discretizer: experiment/agent/policy/discretizer
      projector: experiment/agent/policy/projector
      representation: experiment/agent/policy/representation
      sampler:
        type: sampler/greedy
