# Pendulum swing-up with predictor/multi: the agent's SARSA(lambda) (predictor1, the one that
# drives the policy) and, from the same transitions, TD(lambda) learning the state values of the
# agent's own behaviour on a separate tile-coded V (predictor2). The policy, the Q function and
# the learning curve are those of cfg/pendulum/sarsa_tc.yaml; V is extra.
# Run it with: grld cfg/pendulum/multi_tc.yaml
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 2000
  steps: 0
  rate: 0
  test_interval: 10
  output: pendulum_multi_tc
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
        init_min: [0]
        init_max: [1]
        memory: experiment/agent/policy/projector/memory
        outputs: 1
      sampler:
        type: sampler/epsilon_greedy
        epsilon: [0.05]
    predictor:
      type: predictor/multi
      predictor1:
        type: predictor/sarsa
        alpha: 0.2
        gamma: 0.97
        lambda: 0.65
        projector: experiment/agent/policy/projector
        representation: experiment/agent/policy/representation
        trace:
          type: trace/enumerated/replacing
      predictor2:
        type: predictor/td
        alpha: 0.2
        gamma: 0.97
        lambda: 0.65
        projector:
          type: projector/tile_coding
          tilings: 16
          memory: 8388608
          safe: 0
          resolution: [0.31415, 3.1415]
          wrapping: [6.283, 0]
        representation:
          type: representation/parameterized/linear
          init_min: [0]
          init_max: [0]
          memory: experiment/agent/predictor/predictor2/projector/memory
          outputs: 1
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
