# Cart-pole swing-up with SARSA(lambda) and tile coding on the ODE cart-pole scene
# (addons/ode/scenes/cart_pole.xml, the rigid-body version of dynamics/cart_pole +
# task/cart_pole/swingup; needs the ode add-on), with the agent of cfg/cart_pole/sarsa.yaml.
# environment/ode returns the real step time (0.05 s), so gamma and lambda are given per second:
# gamma^0.05 = 0.97 and (gamma lambda)^0.05 = 0.97 * 0.65, the per-step values of
# cfg/cart_pole/sarsa.yaml. Run it with: grld cfg/ode/cart_pole_sarsa_tc.yaml
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 1000
  steps: 0
  rate: 0
  test_interval: 10
  output: ode_cart_pole_sarsa_tc
  environment:
    type: environment/ode
    xml: cart_pole.xml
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
        memory: 67108864
        safe: 0
        resolution: [2.5, 0.157075, 2.5, 1.57075, 15]
        wrapping: [0, 6.283, 0, 0, 0]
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
      gamma: 0.543794342926747
      lambda: 0.00018124545836335003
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
