#!/usr/bin/env bash
# A parameter sweep from the shell: the SMC's boundary layer phi and its base gain k on a short
# run of the case study, every pair of values one `aiauv-sim run`, run in parallel by GNU
# parallel (Debian package `parallel`, installed by scripts/setup.sh), then one summary table.
# The swept values are stored in each run file (/provenance/overrides) and come out as the
# columns set:controller.gains.phi and set:controller.gains.k (docs/cli.md, "summary").
#
#   scripts/sweep_example.sh [OUT_DIR]      (default: results/sweep_example)
#
# Environment: AIAUV_SIM (default build/aiauv-sim), JOBS (default: the number of cores),
# DURATION_S (default 20).
set -euo pipefail

root_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
sim=${AIAUV_SIM:-$root_dir/build/aiauv-sim}
out=${1:-results/sweep_example}
jobs=${JOBS:-$(nproc)}
duration=${DURATION_S:-20}
command -v parallel >/dev/null || { echo "sweep_example: GNU parallel is missing (apt-get install parallel)" >&2; exit 2; }
mkdir -p "$out"

# One line per case: {1} = phi, {2} = k (all 14 components). --label names the progress lines
# of each run in the merged log; --halt never: a failing case does not stop the others.
parallel --jobs "$jobs" --halt never --line-buffer \
  "$sim" run "$root_dir/scenarios/control/smc_table1.yaml" \
  --set duration_s="$duration" --set integrator.step_s=1e-3 \
  --set controller.gains.phi={1} --set "'controller.gains.k=[{2}, {2}, {2}, {2}, {2}, {2}, {2}, {2}, {2}, {2}, {2}, {2}, {2}, {2}]'" \
  --label phi{1}_k{2} -o "$out/phi{1}_k{2}.h5" \
  ::: 0.03 0.07 ::: 30 50 || echo "sweep_example: some runs failed (see their status below)" >&2

"$sim" summary "$out"/phi*_k*.h5 --csv "$out/summary.csv" \
  --columns run,set:controller.gains.phi,set:controller.gains.k,status,centre_pose.position.final_error,peak_thrust_n
echo "sweep_example: every metric in $out/summary.csv"
