# Supervised fit of a 2-D sum of sines with a forest of 20 extremely randomized trees (Geurts et
# al. 2006) over the stored samples, read as the forest's average (order-0 LLR).
# Run it with: grld cfg/approx/ertree.yaml
experiment:
  type: experiment/approx_test
  train_samples: 2000
  test_samples: 500
  file: ""
  input_min: [0, 0]
  input_max: [2, 2]
  projector:
    type: projector/sample/ertree
    samples: 2000
    trees: 20
    splits: 2
    leaf_size: 3
    inputs: 2
    outputs: 1
  representation:
    type: representation/llr
    order: 0
    outputs: 1
    projector: experiment/projector
  mapping:
    type: mapping/multisine
    inputs: 2
    outputs: 1
    sines: 3
