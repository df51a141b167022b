# The ODE pendulum scene (addons/ode/scenes/pendulum.xml) under a uniformly random voltage policy
# with randomize: 1: a baseline for cfg/ode/pendulum_sarsa_tc.yaml, and the run that measures
# the cost of ODE episodes (docs/ode.md, "Cost"): each episode is the same work, e.g.
#   valgrind --tool=callgrind build/release/bin/grld -q cfg/ode/pendulum_random.yaml experiment/trials=100
#   valgrind --tool=callgrind build/release/bin/grld -q cfg/ode/pendulum_random.yaml experiment/trials=200
# count 10.13 and 20.22 billion instructions (100.9 million per episode).
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 1000
  test_interval: -1
  output: ""
  environment:
    type: environment/ode
    xml: pendulum.xml
    randomize: 1
    visualize: 0
  agent:
    type: agent/fixed
    policy:
      type: mapping/policy/random
      output_min: experiment/environment/action_min
      output_max: experiment/environment/action_max
