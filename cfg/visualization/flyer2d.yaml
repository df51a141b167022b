# Pictures of the flyer2d while it learns. Give this file after the experiment:
#   grld cfg/flyer2d/sarsa.yaml cfg/visualization/flyer2d.yaml
# writes flyer2d/visualization.png every second and when learning ends (visualizer/glut instead of
# visualizer/file shows a window).
visualizer:
  type: visualizer/file
  output: flyer2d
  interval: 1
visualization:
  type: visualization/flyer2d
  state: experiment/environment/state
