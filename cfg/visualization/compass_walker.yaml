# Pictures of the compass walker while it learns. Give this file after the experiment:
#   grld cfg/compass_walker/sarsa_walk.yaml cfg/visualization/compass_walker.yaml
# writes compass_walker/visualization.png every second and when learning ends (visualizer/glut instead of
# visualizer/file shows a window).
visualizer:
  type: visualizer/file
  output: compass_walker
  interval: 1
visualization:
  type: visualization/compass_walker
  state: experiment/environment/state
