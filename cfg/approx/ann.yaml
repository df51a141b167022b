# Supervised fit of a 2-D sum of sines with a neural network (2-20-1, RPROP batch steps) on
# inputs normalized to [0, 1], trained for 2000 epochs over the training set.
# Run it with: grld cfg/approx/ann.yaml
experiment:
  type: experiment/approx_test
  train_samples: 500
  test_samples: 500
  file: ""
  input_min: [0, 0]
  input_max: [2, 2]
  projector:
    type: projector/pre/normalizing
    input_min: [0, 0]
    input_max: [2, 2]
    projector:
      type: projector/identity
  representation:
    type: representation/iterative
    epochs: 2000
    representation:
      type: representation/parameterized/ann
      inputs: 2
      outputs: 1
      hiddens: [20]
      eta: 0
  mapping:
    type: mapping/multisine
    inputs: 2
    outputs: 1
    sines: 3
