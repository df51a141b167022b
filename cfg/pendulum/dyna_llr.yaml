# Pendulum swing-up with Dyna: SARSA(lambda) with tile coding (as cfg/pendulum/sarsa_tc.yaml) that
# also learns from episodes simulated with a transition model learned from the real transitions
# (locally linear regression over the nearest stored transitions). With threads 0 planning is
# synchronous and runs are reproducible. Run it with: grld cfg/pendulum/dyna_llr.yaml
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 110
  steps: 0
  test_interval: 10
  output: pendulum_dyna_llr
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
    type: agent/dyna
    planning_steps: 50
    planning_horizon: 100
    threads: 0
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
      type: predictor/sarsa
      alpha: 0.2
      gamma: 0.97
      lambda: 0.65
      projector: experiment/agent/policy/projector
      representation: experiment/agent/policy/representation
      trace:
        type: trace/enumerated/replacing
    model:
      type: observation_model/approximated
      jacobian_step: 0.001
      control_step: 0.03
      differential: [1, 1]
      wrapping: [6.283185307179586, 0]
      observation_min: experiment/environment/task/observation_min
      observation_max: experiment/environment/task/observation_max
      stddev_limit: 0.1
      projector:
        type: projector/sample/ann
        samples: 20000
        neighbors: 12
        locality: 1
        interval: 100
        incremental: 1
        bucket_size: 10
        error_bound: 0.1
        inputs: 3
      representation:
        type: representation/llr
        ridge: 0.00001
        order: 1
        outputs: 4
        projector: experiment/agent/model/projector
    model_predictor:
      type: predictor/model
      differential: [1, 1]
      wrapping: [6.283185307179586, 0]
      projector: experiment/agent/model/projector
      representation: experiment/agent/model/representation
    model_agent:
      type: agent/td
      policy: experiment/agent/policy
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
