vars:
  min: [-1, -2]
  max: vars/min * -1
  steps: "[3] ** 2"
discretizer:
  type: discretizer/uniform
  min: vars/min
  max: ../vars/max
  steps: vars/steps
projector:
  type: projector/tile_coding
  tilings: 4
  memory: 1024
  resolution: [0.5, 0.5]
representation:
  type: representation/parameterized/linear
  memory: projector/memory
