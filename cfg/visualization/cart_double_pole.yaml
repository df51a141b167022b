# Pictures of the cart double pole while it learns. Give this file after the experiment:
#   grld cfg/cart_double_pole/sarsa.yaml cfg/visualization/cart_double_pole.yaml
# writes cart_double_pole/visualization.png every second and when learning ends (visualizer/glut instead of
# visualizer/file shows a window).
visualizer:
  type: visualizer/file
  output: cart_double_pole
  interval: 1
visualization:
  type: visualization/cart_double_pole
  state: experiment/environment/state
