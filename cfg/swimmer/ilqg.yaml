# Three-segment swimmer reaching (task/swimmer/reaching) with iLQG on the true model: at the
# start of the episode a 100-step (10 s, control step 0.1 s) torque sequence, initially random
# N(0, 5) clipped to +-5 Nm, is optimised through observation_model/fixed (the task inverts its
# observation into a state with segment 1 along x, which the rotation symmetry allows), then
# tracked by the time-indexed feedback gains of the sample feedback policy. The full horizon at
# once from the random sequence (continuation 0) swims further than the continuation from short
# horizons. Run it with: grld -s 1 cfg/swimmer/ilqg.yaml
# Measured (seed 1, about 13 s): the nose ends 11.68 m from the target, return -1329.9; with zero
# torque it stays 13.50 m away, return -1511.6 (tests/learning/modelbased_control_test.cpp).
# Seeds 2 and 3 (other random initial torques): returns -1356.4 and -1381.1.
experiment:
  type: experiment/online_learning
  runs: 1
  trials: 1
  test_interval: 0
  output: swimmer_ilqg
  environment:
    type: environment/modeled
    model:
      type: model/dynamical
      control_step: 0.1
      integration_steps: 5
      dynamics:
        type: dynamics/swimmer
        segments: 3
    task:
      type: task/swimmer/reaching
      segments: 3
      timeout: 10
      randomization: 0
      cx: 1
      cu: 0.01
  agent:
    type: agent/solver
    interval: 1
    policy:
      type: mapping/policy/sample_feedback
      output_min: experiment/environment/task/action_min
      output_max: experiment/environment/task/action_max
    solver:
      type: solver/ilqg
      horizon: 100
      iterations: 50
      continuation: 0
      mean: [0]
      stddev: [5]
      regularization: state
      model:
        type: observation_model/fixed
        jacobian_step: 0.001
        model: experiment/environment/model
        task: experiment/environment/task
      policy: experiment/agent/policy
  test_agent: experiment/agent
