#!/usr/bin/env bash
# Whole-run timings: grld on the reference pendulum experiments, measured with /usr/bin/time,
# then the core micro-benchmarks (grl_bench). Numbers and their discussion: docs/performance.md.
#
#   bench/run_timings.sh [BUILD_DIR]          (default build/release; build it with
#                                              cmake --preset release -DGRL_BUILD_BENCH=ON)
# Environment: REPEAT (runs per experiment, default 3), SARSA_TRIALS (default 11000),
# RANDOM_TRIALS (default 50000), BENCH=0 to skip grl_bench, BENCH_FILTER (default Core: the
# benchmarks of bench/core_bench.cpp), BENCH_MIN_TIME (default 0.5 s).
#
# The machine may be shared: the script prints the load before and after, and reports rates per
# second of user CPU time next to rates per wall-clock second.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/release}
grld=$build/bin/grld
bench=$build/bin/grl_bench
repeat=${REPEAT:-3}
sarsa_trials=${SARSA_TRIALS:-11000}
random_trials=${RANDOM_TRIALS:-50000}
timer=/usr/bin/time

[[ -x $grld ]] || { echo "error: $grld not found; build first (cmake --preset release && cmake --build build/release)" >&2; exit 1; }
[[ -x $timer ]] || { echo "error: $timer not found; install the Debian package 'time' (scripts/setup)" >&2; exit 1; }

echo "# GRL whole-run timings ($(date -u '+%Y-%m-%d %H:%M UTC'))"
echo "machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores"
echo "commit:  $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
echo "build:   $build ($(sed -n 's/^GRL_PGO:BOOL=/GRL_PGO=/p' "$build/CMakeCache.txt" 2>/dev/null || echo 'no cache'))"
echo "load:    $(uptime | sed 's/.*load average/load average/')"
echo

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# run NAME CONFIG TRIALS LEARNING_STEPS [extra grld arguments...]
run() {
  local name=$1 cfg=$2 trials=$3 steps=$4
  shift 4
  printf '%-22s %3s %9s %9s %9s %12s %12s %10s\n' experiment run wall_s user_s peak_MB \
    "steps/s" "steps/user-s" "ns/step"
  for ((i = 1; i <= repeat; ++i)); do
    (cd "$tmp" && "$timer" -f '%e %U %M' -o "$tmp/time" \
      "$grld" -q -s 1 "$root/$cfg" "experiment/trials=$trials" "experiment/output=" "$@")
    read -r wall user peak_kb < "$tmp/time"
    awk -v n="$name" -v i="$i" -v w="$wall" -v u="$user" -v m="$peak_kb" -v s="$steps" 'BEGIN {
      if (s == 0) {  # a start-up measurement: no rates
        printf "%-22s %3d %9.2f %9.2f %9.1f %12s %12s %10s\n", n, i, w, u, m / 1024, "-", "-", "-"
        exit
      }
      uu = (u > 0 ? u : 0.01)
      printf "%-22s %3d %9.2f %9.2f %9.1f %12.0f %12.0f %10.0f\n", n, i, w, u, m / 1024, s / w, s / uu, uu * 1e9 / s
    }'
  done
  echo
}

# SARSA: trials count test episodes (test_interval 10): trials - trials/11 learning episodes of
# 100 steps each. Test steps are run but not counted.
sarsa_learning=$(( (sarsa_trials - sarsa_trials / 11) * 100 ))
echo "## cfg/pendulum/sarsa_tc.yaml, $sarsa_trials trials = $sarsa_learning learning steps"
run sarsa_tc cfg/pendulum/sarsa_tc.yaml "$sarsa_trials" "$sarsa_learning"

# Random policy: every episode is a (non-learning) stepping episode of 100 steps.
random_steps=$(( random_trials * 100 ))
echo "## cfg/pendulum/random.yaml, $random_trials trials = $random_steps steps"
run random cfg/pendulum/random.yaml "$random_trials" "$random_steps"

# Start-up with a 2^26-entry tile-coding table and linear representation: one episode.
echo "## cfg/pendulum/sarsa_tc.yaml with memory 2^26 (67108864), 1 trial (start-up + 100 steps)"
run startup_2^26 cfg/pendulum/sarsa_tc.yaml 1 0 experiment/agent/policy/projector/memory=67108864

if [[ ${BENCH:-1} != 0 && -x $bench ]]; then
  echo "## grl_bench (Time = wall clock per item, CPU = user+system CPU per item)"
  "$bench" --benchmark_filter="${BENCH_FILTER:-Core}" --benchmark_min_time="${BENCH_MIN_TIME:-0.5}" 2>&1 |
    grep -v '^\*\*\*WARNING'
  echo
fi

echo "load:    $(uptime | sed 's/.*load average/load average/')"
