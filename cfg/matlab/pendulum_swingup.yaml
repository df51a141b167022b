# Pendulum swing-up for the MEX interface (manual 9.1): spec = grl_env('cfg/matlab/pendulum_swingup.yaml')
# A top-level 'environment'; the agent lives in Octave/Matlab (or in cfg/matlab/sarsa.yaml via
# grl_agent). The reference file also has a 'visualizer' and a 'visualization' of
# environment/state; this build has no visualization types, so they are left out.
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
