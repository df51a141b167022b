# Pictures of the pinball while it learns. Give this file after the experiment:
#   grld cfg/pinball/sarsa.yaml cfg/visualization/pinball.yaml
# writes pinball/visualization.png every second and when learning ends (visualizer/glut instead of
# visualizer/file shows a window).
visualizer:
  type: visualizer/file
  output: pinball
  interval: 1
visualization:
  type: visualization/pinball
  state: experiment/environment/state
