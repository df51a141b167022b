# Pictures of the pendulum swing-up while it learns. Give this file after the experiment:
#   grld cfg/pendulum/sarsa_tc.yaml cfg/visualization/pendulum.yaml
# writes pendulum/visualization.png (the pendulum), pendulum/value.png (the greedy policy's value
# over angle x angular velocity, with the current state as a dot) and pendulum/angle.png (the
# angle over the last 200 steps) every second and when learning ends. For windows instead of
# files, use cfg/visualization/pendulum_glut.yaml.
visualizer:
  type: visualizer/file
  output: pendulum
  interval: 1
visualization:
  type: visualization/pendulum
  state: experiment/environment/state
value:
  type: visualization/field/policy/value
  policy: experiment/test_agent/policy
  field_dims: [0, 1]
  input_min: experiment/environment/task/observation_min
  input_max: experiment/environment/task/observation_max
  points: 4096
  savepoints: 1048576
  projection: mean
  state: experiment/state
angle:
  type: visualization/state
  state: experiment/environment/state
  input_dims: [0, 1]
  input_min: [-3.1416, -12.566]
  input_max: [3.1416, 12.566]
  memory: 200
