# Windows showing the pendulum and the value of its greedy policy while it learns:
#   grld cfg/pendulum/sarsa_tc.yaml cfg/visualization/pendulum_glut.yaml experiment/rate=30
# (rate=30 runs the control loop at 30 Hz so the swing is watchable). In the value window,
# 's' saves the field at `savepoints` resolution as grl_value.png and grl_value.txt.
visualizer:
  type: visualizer/glut
visualization:
  type: visualization/pendulum
  state: experiment/environment/state
value:
  type: visualization/field/policy/value
  policy: experiment/test_agent/policy
  input_min: experiment/environment/task/observation_min
  input_max: experiment/environment/task/observation_max
  points: 4096
  savepoints: 262144
  state: experiment/state
