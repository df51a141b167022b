# Pictures of the acrobot while it learns. Give this file after the experiment:
#   grld cfg/acrobot/sarsa_balancing.yaml cfg/visualization/acrobot.yaml
# writes acrobot/visualization.png every second and when learning ends (visualizer/glut instead of
# visualizer/file shows a window).
visualizer:
  type: visualizer/file
  output: acrobot
  interval: 1
visualization:
  type: visualization/acrobot
  state: experiment/environment/state
