# Compass walker: learn to walk down a 0.004 rad slope with SARSA(lambda) and tile coding
# (environment facts, section 9). Hip torques {-1.2, 0, 1.2}; a fall gives -100 and ends the episode.
experiment:
  type: experiment/online_learning
  runs: 5
  trials: 2000
  steps: 0
  rate: 0
  test_interval: 10
  output: compass_walker_sarsa_walk
  environment:
    type: environment/modeled
    model:
      type: model/compass_walker
      control_step: 0.2
      integration_steps: 20
      slope_angle: 0.004
    task:
      type: task/compass_walker/walk
      timeout: 100
      initial_state_variation: 0.2
      slope_angle: 0.004
      negative_reward: -100
      observe: [1, 1, 1, 1, 1, 0, 0]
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
        resolution: [0.0838, 0.1047, 0.1111, 0.2222, 10, 1.2]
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
      alpha: 0.4
      gamma: 0.99
      lambda: 0.92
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
