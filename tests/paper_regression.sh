#!/usr/bin/env bash
# Regression check of one paper scenario (ctest runs one per scenario of scenarios/paper/ and
# scenarios/paper_restoring/):
#  1. the short run (scripts/paper_short_run.sh) of scenarios/SET/NAME.yaml must match its
#     committed reference tests/data/SET_short/NAME.h5 within rtol 1e-9 / atol 1e-9 on every
#     dataset (provenance aside): a change of any result shows up here. (1e-6 while PID and
#     feedback linearisation differentiated zeta_r numerically; the exact rate leaves rounding,
#     a few 1e-12 between builds that reorder floating-point operations);
#  2. the short run of the fast variant NAME_fast.yaml must match the same reference within
#     rtol 1e-3 / atol 1e-4 on the states and task signals: the fast integrators stay close to
#     the paper's fixed-step RK4.
# Deliberate changes: scripts/update_references.sh regenerates the references and reports what
# changed.
#
#   tests/paper_regression.sh BIN NAME [SET]      (SET: paper, the default, or paper_restoring)
set -euo pipefail
[ $# -eq 2 ] || [ $# -eq 3 ] || { echo "usage: $0 BIN NAME [SET]" >&2; exit 2; }
bin=$1 name=$2 set=${3:-paper}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
reference="$root/tests/data/${set}_short/$name.h5"
[ -f "$reference" ] || { echo "no reference $reference (scripts/update_references.sh makes it)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$root/scripts/paper_short_run.sh" "$bin" "$root/scenarios/$set/$name.yaml" "$work/$name.h5"
echo "== $name against its reference"
"$bin" compare "$work/$name.h5" "$reference" --rtol 1e-9 --atol 1e-9 -q

if [ -f "$root/scenarios/$set/${name}_fast.yaml" ]; then
  "$root/scripts/paper_short_run.sh" "$bin" "$root/scenarios/$set/${name}_fast.yaml" "$work/fast.h5"
  echo "== ${name}_fast against the RK4 reference"
  "$bin" compare "$work/fast.h5" "$reference" --rtol 1e-3 --atol 1e-4 -q \
    --datasets /tasks /base /velocity /joints /control/zeta_ref
fi
