# Parameter study of the reference experiment: SARSA(lambda) learning rate on the pendulum
# swing-up, five log-spaced values from 0.02 to 0.5, crossed with two trace decays, five runs each
# (50 runs). Metric: the mean test return over the last 10% of the reported (test) episodes.
#   grls cfg/sweeps/pendulum_alpha.yaml                 # all cores of this machine
#   grls --slurm --chunk 5 cfg/sweeps/pendulum_alpha.yaml
#   mpirun -np 8 grls --mpi cfg/sweeps/pendulum_alpha.yaml
# Results (and summary.csv / summary.md) go to results/pendulum_alpha in the working directory.
base: ../pendulum/sarsa_tc.yaml
set:
  experiment/trials: 1100
parameters:
  experiment/agent/predictor/alpha: {log: [0.02, 0.5, 5]}
  experiment/agent/predictor/lambda: [0.65, 0.9]
runs: 5
seed: 0
results: results/pendulum_alpha
metric: final
fraction: 0.1
goal: max
