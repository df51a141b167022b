# Pictures of the cart pole while it learns. Give this file after the experiment:
#   grld cfg/cart_pole/sarsa.yaml cfg/visualization/cart_pole.yaml
# writes cart_pole/visualization.png every second and when learning ends (visualizer/glut instead of
# visualizer/file shows a window).
visualizer:
  type: visualizer/file
  output: cart_pole
  interval: 1
visualization:
  type: visualization/cart_pole
  state: experiment/environment/state
# Cart position and pole angle over the last 500 steps.
state:
  type: visualization/state
  state: experiment/environment/state
  input_dims: [0, 1]
  input_min: [-2.4, -3.1416]
  input_max: [2.4, 3.1416]
  memory: 500
