# Supervised fit of a 2-D sum of sines (mapping/multisine) with a Fourier basis of order 6
# (49 features) and a linear representation (normalized LMS, alpha = 1), trained for 10 epochs.
# Run it with: grld cfg/approx/fourier.yaml   (prints the test CSV; the RMSE is logged)
experiment:
  type: experiment/approx_test
  train_samples: 1000
  test_samples: 500
  file: ""
  input_min: [0, 0]
  input_max: [2, 2]
  projector:
    type: projector/fourier
    input_min: [0, 0]
    input_max: [2, 2]
    order: 6
    parity: even
  representation:
    type: representation/iterative
    epochs: 10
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
