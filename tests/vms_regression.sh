#!/usr/bin/env bash
# Regression and convergence check of one scenario of scenarios/vms/ (ctest runs one per file):
#  1. the run of scripts/vms_short_run.sh must match its committed reference
#     tests/data/vms_short/NAME.h5 within rtol 1e-6 / atol 1e-6 on every dataset (provenance
#     aside): a change of any result shows up here;
#  2. the run must have completed, and every task must end within 1e-3 (m or rad) of its
#     set-point (the final errors of `aiauv-sim summary --format csv`) but two that are not meant
#     to: joint_centre, the lowest priority, which gets only what the null spaces leave, and the
#     space robot's base_pose.position, which tells the SRMTP that the base's translation is not
#     a DOF to plan with and drifts as momentum conservation makes it
#     (configs/tasks/space_dual_arm_tasks.yaml).
# Deliberate changes: scripts/update_references.sh --set vms regenerates the references.
#
#   tests/vms_regression.sh BIN NAME
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 BIN NAME" >&2; exit 2; }
bin=$1 name=$2
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
reference="$root/tests/data/vms_short/$name.h5"
[ -f "$reference" ] || { echo "no reference $reference (scripts/update_references.sh --set vms makes it)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$root/scripts/vms_short_run.sh" "$bin" "$root/scenarios/vms/$name.yaml" "$work/$name.h5"
echo "== $name against its reference"
"$bin" compare "$work/$name.h5" "$reference" --rtol 1e-6 --atol 1e-6 -q

echo "== $name: final task errors"
"$bin" summary "$work/$name.h5" --format csv > "$work/summary.csv"
awk -F, -v tol=1e-3 -v skip='^(joint_centre|base_pose\.position)\.' \
  -f "$root/tests/support/final_errors_within.awk" "$work/summary.csv"
