# Pictures of the tlm while it learns. Give this file after the experiment:
#   grld cfg/tlm/sarsa.yaml cfg/visualization/tlm.yaml
# writes tlm/visualization.png every second and when learning ends (visualizer/glut instead of
# visualizer/file shows a window).
visualizer:
  type: visualizer/file
  output: tlm
  interval: 1
visualization:
  type: visualization/tlm
  state: experiment/environment/state
