# Pictures of the swimmer while it learns. Give this file after the experiment:
#   grld cfg/swimmer/sarsa.yaml cfg/visualization/swimmer.yaml
# writes swimmer/visualization.png every second and when learning ends (visualizer/glut instead of
# visualizer/file shows a window).
visualizer:
  type: visualizer/file
  output: swimmer
  interval: 1
visualization:
  type: visualization/swimmer
  state: experiment/environment/state
