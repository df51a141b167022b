# Compass walker tracking a hip velocity of 0.12 (task/compass_walker/vref, environment facts,
# section 9) with SARSA(lambda) and tile coding, on the sandbox version of the walker
# (environment/sandbox + sandbox_model/compass_walker, whose state lives inside the model) with
# the hip velocity averaged over each 0.2 s control step. Reward 0.1 max(0, 4 - 100 (v - 0.12)^2)
# per control step (at most 0.4), -100 for a fall. Hip torques {-10, -5, 0, 5, 10}.
# Run it with: grld cfg/compass_walker/sarsa_vref.yaml
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 2000
  steps: 0
  rate: 0
  test_interval: 10
  output: compass_walker_sarsa_vref
  environment:
    type: environment/sandbox
    model:
      type: sandbox_model/compass_walker
      control_step: 0.2
      integration_steps: 20
      slope_angle: 0.004
      use_avg_velocity: 1
    task:
      type: task/compass_walker/vref
      timeout: 100
      initial_state_variation: 0.2
      slope_angle: 0.004
      negative_reward: -100
      observe: [1, 1, 1, 1, 1, 1, 0]
      reference_velocity: 0.12
      per_step_reward: 0
  agent:
    type: agent/td
    policy:
      type: mapping/policy/value/q
      discretizer:
        type: discretizer/uniform
        min: experiment/environment/task/action_min
        max: experiment/environment/task/action_max
        steps: [5]
      projector:
        type: projector/tile_coding
        tilings: 16
        memory: 8388608
        safe: 0
        resolution: [0.0838, 0.1047, 0.1111, 0.2222, 10, 0.05, 5]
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
