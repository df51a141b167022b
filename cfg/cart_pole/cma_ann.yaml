# Cart-pole balancing by direct policy search: CMA-ES over the 31 weights of a neural network
# policy (4 normalised inputs, 5 hidden units, 1 output), each candidate evaluated on 10
# episodes; the test agent runs the best candidate so far without exploration.
# Run it with: grld cfg/cart_pole/cma_ann.yaml
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 10000
  steps: 0
  test_interval: 10
  output: cart_pole_cma_ann
  environment:
    type: environment/modeled
    model:
      type: model/dynamical
      control_step: 0.05
      integration_steps: 5
      dynamics:
        type: dynamics/cart_pole
    task:
      type: task/cart_pole/balancing
      timeout: 9.99
  agent:
    type: agent/black_box
    episodes: 10
    optimizer:
      type: optimizer/cma
      population: 0
      sigma: [1]
      policy:
        type: mapping/policy/parameterized/action
        sigma: [0]
        output_min: experiment/environment/task/action_min
        output_max: experiment/environment/task/action_max
        projector:
          type: projector/pre/normalizing
          input_min: experiment/environment/task/observation_min
          input_max: experiment/environment/task/observation_max
          projector:
            type: projector/identity
        representation:
          type: representation/parameterized/ann
          inputs: 4
          outputs: 1
          hiddens: [5]
          eta: 0.7
  test_agent:
    type: agent/fixed
    policy: experiment/agent/optimizer/policy
