#!/bin/sh
# Sweep throughput and per-run overhead of grls's executors (docs/performance.md, "Sweeps").
#   bench/sweep_timings.sh [BIN_DIR] [REPEATS]
# BIN_DIR holds grls and grld (default build/release/bin). Slurm is measured when
# tests/apps/slurm_local.sh can start a local cluster, MPI when mpirun exists.
set -eu
src=$(cd "$(dirname "$0")/.." && pwd)
bin=$(cd "${1:-$src/build/release/bin}" && pwd)
repeats=${2:-3}
work=$(mktemp -d /tmp/grls-bench.XXXXXX)
trap 'sh "$src/tests/apps/slurm_local.sh" stop "$work/cluster" >/dev/null 2>&1 || true; rm -rf "$work"' EXIT
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", b - a }'; }

# Throughput: 8 runs of the reference pendulum experiment cut to 1100 episodes (~110,000 steps).
cat > "$work/throughput.yaml" <<YAML
base: $src/cfg/pendulum/sarsa_tc.yaml
set: {experiment/trials: 1100}
parameters:
  experiment/agent/predictor/alpha: [0.1, 0.2, 0.3, 0.4]
runs: 2
results: $work/throughput
YAML
# Overhead: 40 runs of one 100-step episode each (the experiment itself takes ~1 ms).
cat > "$work/overhead.yaml" <<YAML
base: $src/cfg/pendulum/sarsa_tc.yaml
set: {experiment/trials: 1, experiment/test_interval: -1}
parameters:
  experiment/agent/predictor/alpha: {linear: [0.1, 0.5, 40]}
runs: 1
results: $work/overhead
YAML

echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "== throughput: 8 runs x 110,000 steps"
for r in $(seq "$repeats"); do
  for j in 1 2; do
    rm -rf "$work/throughput"
    l=$(cut -d' ' -f1 /proc/loadavg)
    /usr/bin/time -f "%e %U %S" -o "$work/time" "$bin/grls" -j $j --plain -q "$work/throughput.yaml" 2>/dev/null
    read -r wall user sys < "$work/time"
    echo "repeat $r  -j $j  wall $wall s  cpu $(awk -v u="$user" -v s="$sys" 'BEGIN { print u + s }') s  (load before $l)"
  done
done

echo "== per-run overhead: 40 runs of one episode"
for r in $(seq "$repeats"); do
  # Baseline: grld itself, 40 times in a row, same configuration.
  t0=$(now)
  for i in $(seq 40); do
    "$bin/grld" -q --plain -s "$i" "$src/cfg/pendulum/sarsa_tc.yaml" experiment/trials=1 \
      experiment/test_interval=-1 "experiment/output=$work/base/out" >/dev/null 2>&1
  done
  t1=$(now)
  echo "repeat $r  grld x40            $(elapsed "$t0" "$t1") s"
  rm -rf "$work/overhead"; t0=$(now); "$bin/grls" -j 1 --plain -q "$work/overhead.yaml" 2>/dev/null; t1=$(now)
  echo "repeat $r  grls -j 1           $(elapsed "$t0" "$t1") s"
  rm -rf "$work/overhead"; t0=$(now); "$bin/grls" -j 1 --in-process --plain -q "$work/overhead.yaml" 2>/dev/null; t1=$(now)
  echo "repeat $r  grls -j 1 --in-process $(elapsed "$t0" "$t1") s"
  if command -v mpirun >/dev/null 2>&1; then
    rm -rf "$work/overhead"; t0=$(now)
    mpirun --oversubscribe --allow-run-as-root -np 1 "$bin/grls" --mpi --plain -q "$work/overhead.yaml" 2>/dev/null
    t1=$(now)
    echo "repeat $r  mpirun -np 1 grls --mpi $(elapsed "$t0" "$t1") s"
  fi
done

if conf=$(sh "$src/tests/apps/slurm_local.sh" start "$work/cluster" 2>/dev/null); then
  # Once each: an array of 40 one-run tasks takes about a minute on a local cluster.
  for chunk in 1 40; do
    for r in 1; do
      rm -rf "$work/overhead"; t0=$(now)
      SLURM_CONF=$conf "$bin/grls" --slurm --wait --chunk $chunk --plain -q "$work/overhead.yaml" >/dev/null 2>&1
      t1=$(now)
      # Time inside the cluster: first run started (command.txt) to last run done (result.yaml).
      span=$(find "$work/overhead/runs" \( -name command.txt -o -name result.yaml \) -printf '%T@\n' |
             sort -n | sed -n '1p;$p' | tr '\n' ' ' | awk '{print $2 - $1}')
      echo "repeat $r  slurm --chunk $chunk  submit-to-summary $(elapsed "$t0" "$t1") s, first start to last result $span s"
    done
  done
else
  echo "(no local Slurm cluster: Slurm not measured)"
fi
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
