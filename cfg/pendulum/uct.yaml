# Pendulum swing-up by Monte-Carlo tree search through the true model (mapping/policy/uct).
# `iterations` fixes the search per decision, so runs are reproducible; set it to 0 to search for
# `budget` seconds of wall-clock time per decision instead, as the reference does.
# Run it with: grld cfg/pendulum/uct.yaml
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 1
  test_interval: 0
  output: pendulum_uct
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
    type: agent/fixed
    policy:
      type: mapping/policy/uct
      model:
        type: observation_model/fixed
        model: experiment/environment/model
        task: experiment/environment/task
      discretizer:
        type: discretizer/uniform
        min: experiment/environment/task/action_min
        max: experiment/environment/task/action_max
        steps: [3]
      gamma: 1
      epsilon: 100  # UCB1 exploration constant, in reward units: returns here are in the thousands
      horizon: 100
      budget: 0.05
      iterations: 300
  test_agent: experiment/agent
