# Supervised fit of a 2-D sum of sines with locally linear regression over the 20 nearest stored
# samples (k-d tree search).
# Run it with: grld cfg/approx/llr.yaml
experiment:
  type: experiment/approx_test
  train_samples: 2000
  test_samples: 500
  file: ""
  input_min: [0, 0]
  input_max: [2, 2]
  projector:
    type: projector/sample/ann
    samples: 2000
    neighbors: 20
    locality: 1
    interval: 100
    incremental: 1
    bucket_size: 10
    error_bound: 0.1
    inputs: 2
  representation:
    type: representation/llr
    ridge: 0.00001
    order: 1
    outputs: 1
    projector: experiment/projector
  mapping:
    type: mapping/multisine
    inputs: 2
    outputs: 1
    sines: 3
