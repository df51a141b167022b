# Pictures of the windy while it learns. Give this file after the experiment:
#   grld cfg/windy/sarsa.yaml cfg/visualization/windy.yaml
# writes windy/visualization.png every second and when learning ends (visualizer/glut instead of
# visualizer/file shows a window).
visualizer:
  type: visualizer/file
  output: windy
  interval: 1
visualization:
  type: visualization/windy
  state: experiment/environment/state
# The (epsilon-greedy) policy's value over the grid (X, Y), with the agent as a dot.
value:
  type: visualization/field/policy/value
  policy: experiment/agent/policy
  input_min: experiment/environment/task/observation_min
  input_max: experiment/environment/task/observation_max
  points: 70
  state: experiment/state
