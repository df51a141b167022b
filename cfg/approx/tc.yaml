# Supervised fit of a 2-D sum of sines with hashed tile coding (16 tilings of 0.4 x 0.4 tiles)
# and a linear representation (binary features: each write moves the prediction to the target).
# Run it with: grld cfg/approx/tc.yaml
experiment:
  type: experiment/approx_test
  train_samples: 4000
  test_samples: 500
  file: ""
  input_min: [0, 0]
  input_max: [2, 2]
  projector:
    type: projector/tile_coding
    tilings: 16
    memory: 65536
    resolution: [0.4, 0.4]
  representation:
    type: representation/parameterized/linear
    init_min: [0]
    init_max: [0]
    memory: experiment/projector/memory
  mapping:
    type: mapping/multisine
    inputs: 2
    outputs: 1
    sines: 3
