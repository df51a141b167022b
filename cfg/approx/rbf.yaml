# Supervised fit of a 2-D sum of sines with a 21 x 21 grid of triangular radial basis functions
# (multilinear interpolation) and a linear representation (normalized LMS, alpha = 1), 5 epochs.
# Run it with: grld cfg/approx/rbf.yaml
experiment:
  type: experiment/approx_test
  train_samples: 2000
  test_samples: 500
  file: ""
  input_min: [0, 0]
  input_max: [2, 2]
  projector:
    type: projector/rbf
    input_min: [0, 0]
    input_max: [2, 2]
    steps: [21, 21]
  representation:
    type: representation/iterative
    epochs: 5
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
