# Pendulum swing-up with SARSA(lambda) and tile coding on the ODE pendulum scene
# (addons/ode/scenes/pendulum.xml, the rigid-body version of dynamics/pendulum +
# task/pendulum/swingup; needs the ode add-on). environment/ode returns the real step time
# (0.03 s), so gamma and lambda are given per second: gamma^0.03 = 0.97 and
# (gamma lambda)^0.03 = 0.97 * 0.65, the per-step values of cfg/pendulum/sarsa_tc.yaml.
# 2000 episodes (including a greedy test episode after every 10 learning episodes), 100 steps of
# 0.03 s each. Run it with: grld cfg/ode/pendulum_sarsa_tc.yaml
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 2000
  steps: 0
  rate: 0
  test_interval: 10
  output: ode_pendulum_sarsa_tc
  environment:
    type: environment/ode
    xml: pendulum.xml
    randomize: 0
    visualize: 0
  agent:
    type: agent/td
    policy:
      type: mapping/policy/value/q
      discretizer:
        type: discretizer/uniform
        min: experiment/environment/action_min
        max: experiment/environment/action_max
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
      gamma: 0.3622912197384162
      lambda: 5.80468363259941e-07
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
