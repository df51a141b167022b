# Pendulum swing-up learned from random transitions only (experiment/batch_learning): each batch
# draws 10,000 transitions with observations uniform over the task's observation range and
# actions uniform over the three discrete actions, and Q-learning (expected SARSA whose target
# policy is greedy; no trace, the transitions are unrelated) with tile coding learns from them.
# After each batch a greedy test episode from the bottom measures the policy. After 30 batches
# the test return is about -1100 to -1180 over seeds 1-5 (hanging still gives -4935, spinning at
# full voltage -3508); tests/learning/batch_learning_test.cpp requires better than -1300.
# Run it with: grld cfg/pendulum/batch_q_tc.yaml
experiment:
  type: experiment/batch_learning
  runs: 1
  batches: 30
  batch_size: 10000
  output: pendulum_batch_q_tc
  model:
    type: model/dynamical
    control_step: 0.03
    integration_steps: 5
    dynamics:
      type: dynamics/pendulum
  task:
    type: task/pendulum/swingup
    timeout: 2.99
  predictor:
    type: predictor/expected_sarsa
    alpha: 0.2
    gamma: 0.97
    lambda: 0
    policy:
      type: mapping/policy/value/q
      discretizer:
        type: discretizer/uniform
        min: experiment/task/action_min
        max: experiment/task/action_max
        steps: [3]
      projector:
        type: projector/tile_coding
        tilings: 16
        memory: 8388608
        resolution: [0.31415, 3.1415, 3]
        wrapping: [6.283, 0, 0]
      representation:
        type: representation/parameterized/linear
        init_min: [0]
        init_max: [1]
        memory: experiment/predictor/policy/projector/memory
      sampler:
        type: sampler/greedy
    projector: experiment/predictor/policy/projector
    representation: experiment/predictor/policy/representation
  discretizer: experiment/predictor/policy/discretizer
  test_agent:
    type: agent/fixed
    policy: experiment/predictor/policy
