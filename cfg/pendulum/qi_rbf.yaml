# Pendulum swing-up by value iteration through the true model: Q-iteration (predictor/full/qi)
# with triangular RBFs on a state grid, swept over the grid's centres by solver/vi. Every episode
# is a greedy test episode after one more solve (`sweeps` sweeps). The reference result
# (a 101x101x3 grid) is a test return of about -797; this coarser grid reaches it within a few
# percent. Run it with: grld cfg/pendulum/qi_rbf.yaml
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 10
  test_interval: 0
  output: pendulum_qi_rbf
  environment:
    type: environment/modeled
    model:
      type: model/dynamical
      control_step: 0.03
      integration_steps: 5
      dynamics:
        type: dynamics/pendulum
    task:
      type: task/pendulum/swingup
      timeout: 2.99
      randomization: 0
  agent:
    type: agent/solver
    interval: 1
    policy:
      type: mapping/policy/value/q
      discretizer:
        type: discretizer/uniform
        min: experiment/environment/task/action_min
        max: experiment/environment/task/action_max
        steps: [3]
      projector:
        type: projector/rbf
        steps: [51, 51, 3]
      representation:
        type: representation/parameterized/linear
        init_min: [0]
        init_max: [0]
        memory: experiment/agent/policy/projector/memory
        outputs: 1
      sampler:
        type: sampler/greedy
    solver:
      type: solver/vi
      sweeps: 20
      discretizer:
        type: discretizer/uniform
        min: experiment/environment/task/observation_min
        max: experiment/environment/task/observation_max
        steps: [51, 51]
      predictor:
        type: predictor/full/qi
        gamma: 0.97
        model:
          type: observation_model/fixed
          model: experiment/environment/model
          task: experiment/environment/task
        discretizer: experiment/agent/policy/discretizer
        projector: experiment/agent/policy/projector
        representation: experiment/agent/policy/representation
  test_agent: experiment/agent
