#!/usr/bin/env bash
# Whole-process timings of issue 11's target table (the in-process rows are
# bench/speed_bench.cc): `rotoraero analyze cases/stiff-inplane.toml --mu 0.3` (RUNS
# times, default 5) and `rotoraero paper --no-plots` (PAPER_RUNS times, default 1),
# printing the median wall time of each. The machine is shared: quote medians with the
# load (uptime) next to them.
#
#   bash scripts/bench-cli.sh                 # uses build/apps/rotoraero
#   ROTORAERO=/path/to/rotoraero RUNS=9 PAPER_RUNS=3 bash scripts/bench-cli.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${ROTORAERO:-build/apps/rotoraero}
runs=${RUNS:-5}
paper_runs=${PAPER_RUNS:-1}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# Median of the wall times (seconds) of `runs` executions of the command.
median() {
  local n=$1
  shift
  local times=()
  for _ in $(seq "$n"); do
    local t0 t1
    t0=$(date +%s.%N)
    "$@" >/dev/null 2>&1
    t1=$(date +%s.%N)
    times+=("$(echo "$t1 - $t0" | bc -l)")
  done
  printf '%s\n' "${times[@]}" | sort -g | awk '{a[NR] = $1} END {
    m = (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2; printf "%.3f", m }'
}

echo "load: $(uptime)"
echo "analyze stiff mu 0.3 (default), median of $runs: $(median "$runs" "$bin" analyze cases/stiff-inplane.toml --mu 0.3) s"
echo "analyze stiff mu 0.3 (method integrate), median of $runs: $(median "$runs" "$bin" analyze cases/stiff-inplane.toml --mu 0.3 --set solution.method=integrate) s"
echo "paper --no-plots, median of $paper_runs: $(median "$paper_runs" "$bin" paper --no-plots -o "$out/paper") s"
