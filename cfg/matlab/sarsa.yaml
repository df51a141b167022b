# SARSA(lambda) with tile coding for the MEX interface (manual 9.2): grl_agent('init', 'cfg/matlab/sarsa.yaml')
# A top-level 'agent' for the pendulum swing-up of cfg/matlab/pendulum_swingup.yaml: the
# observation is [angle (0..2pi), angular velocity (-12pi..12pi)], the action a voltage in [-3, 3].
# The ranges are written out because the environment is in another file.
agent:
  type: agent/td
  policy:
    type: mapping/policy/value/q
    discretizer:
      type: discretizer/uniform
      min: [-3]
      max: [3]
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
      memory: agent/policy/projector/memory
      outputs: 1
    sampler:
      type: sampler/epsilon_greedy
      epsilon: [0.05]
  predictor:
    type: predictor/sarsa
    alpha: 0.2
    gamma: 0.97
    lambda: 0.65
    projector: agent/policy/projector
    representation: agent/policy/representation
    trace:
      type: trace/enumerated/replacing
