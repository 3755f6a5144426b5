#!/usr/bin/env bash
# Throughput of `aiauv-sim sweep` (docs/sweeps.md): the 20 cases of
# scenarios/studies/throughput.yaml with --jobs 1 and --jobs N (default 2), wall time, cases per
# minute and the speed-up. Each run starts from an empty directory (no resume).
#
#   scripts/sweep_throughput.sh [JOBS]        Environment: AIAUV_SIM (default build/aiauv-sim)
set -euo pipefail

root_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
sim=${AIAUV_SIM:-$root_dir/build/aiauv-sim}
jobs=${1:-2}
study=$root_dir/scenarios/studies/throughput.yaml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

run() {
  local start end
  start=$(date +%s.%N)
  "$sim" sweep "$study" -o "$work/jobs$1" --jobs "$1" 2>/dev/null || { echo "sweep_throughput: the sweep failed" >&2; exit 1; }
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { print b - a }'
}

t1=$(run 1)
tn=$(run "$jobs")
cases=$(($(wc -l < "$work/jobs1/manifest.csv") - 1))
printf '| jobs | wall time [s] | cases per minute | speed-up |\n|---|---|---|---|\n'
awk -v n="$cases" -v t1="$t1" -v tn="$tn" -v j="$jobs" 'BEGIN {
  printf "| 1 | %.1f | %.1f | 1 |\n", t1, 60 * n / t1
  printf "| %d | %.1f | %.1f | %.2f |\n", j, tn, 60 * n / tn, t1 / tn
}'
