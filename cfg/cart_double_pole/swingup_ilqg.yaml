# Cart-double-pole swing-up (task/cart_double_pole/swingup, both poles hanging) with iLQG on the
# true model: at the start of the episode a 200-step (10 s) force sequence from zero is optimised
# through observation_model/fixed (continuation over horizons 13, 25, 50, 100, 200) and tracked
# by the time-indexed feedback gains of the sample feedback policy; the same trajectory swings
# both poles up and then balances them. The task's `wrap_angles: 0` keeps the observed angles
# (theta + pi) continuous: wrapped into [0, 2pi) they jump where the poles hang, which breaks
# the numerical linearisation and the feedback around the start.
# Run it with: grld -s 1 cfg/cart_double_pole/swingup_ilqg.yaml
# Measured (seed 1, about 18 s): both poles end within 0.04 rad of upright with angular rates
# below 0.06 rad/s, the cart 0.06 m from the centre, return -1906.6; with zero force the poles
# keep hanging, return -3902.3 (tests/learning/modelbased_control_test.cpp).
# Not robust: the start angle of pole 1 is random, and from seed 2 the optimised trajectory runs
# into the end stop after 134 steps (the -10000 penalty is a step that iLQG's derivatives do not
# see; return -11543), seed 3 gives -2155.1; with 50 instead of 100 iterations seed 1 also ends at
# the end stop.
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 1
  test_interval: 0
  output: cart_double_pole_swingup_ilqg
  environment:
    type: environment/modeled
    model:
      type: model/dynamical
      control_step: 0.05
      integration_steps: 5
      dynamics:
        type: dynamics/cart_double_pole
    task:
      type: task/cart_double_pole/swingup
      timeout: 9.99
      wrap_angles: 0
  agent:
    type: agent/solver
    interval: 1
    policy:
      type: mapping/policy/sample_feedback
      output_min: experiment/environment/task/action_min
      output_max: experiment/environment/task/action_max
    solver:
      type: solver/ilqg
      horizon: 200
      iterations: 100
      mean: [0]
      stddev: [0]
      regularization: state
      model:
        type: observation_model/fixed
        jacobian_step: 0.001
        model: experiment/environment/model
        task: experiment/environment/task
      policy: experiment/agent/policy
  test_agent: experiment/agent
