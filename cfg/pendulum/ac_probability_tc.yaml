# Pendulum swing-up with an actor-critic over discrete actions (predictor/ac/probability) and tile
# coding: a TD(lambda) state-value critic and action preferences p(s, a) += beta delta; the policy
# draws actions with probabilities proportional to exp(p(s, a)).
# Run it with: grld cfg/pendulum/ac_probability_tc.yaml
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 2000
  steps: 0
  rate: 0
  test_interval: 10
  output: pendulum_ac_probability_tc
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
      type: mapping/policy/action_probability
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
        init_max: [0]
        memory: experiment/agent/policy/projector/memory
        outputs: 1
    predictor:
      type: predictor/ac/probability
      alpha: 0.2
      beta: 0.1
      gamma: 0.97
      lambda: 0.65
      critic_projector:
        type: projector/tile_coding
        tilings: 16
        memory: 8388608
        safe: 0
        resolution: [0.31415, 3.1415]
        wrapping: [6.283, 0]
      critic_representation:
        type: representation/parameterized/linear
        init_min: [0]
        init_max: [1]
        memory: experiment/agent/predictor/critic_projector/memory
        outputs: 1
      critic_trace:
        type: trace/enumerated/replacing
      actor_projector: experiment/agent/policy/projector
      actor_representation: experiment/agent/policy/representation
      actor_trace:
        type: trace/enumerated/replacing
      discretizer: experiment/agent/policy/discretizer
  test_agent:
    type: agent/fixed
    policy:
      type: mapping/policy/value/q
      discretizer: experiment/agent/policy/discretizer
      projector: experiment/agent/policy/projector
      representation: experiment/agent/policy/representation
      sampler:
        type: sampler/greedy
