#!/usr/bin/env bash
# Regression of the regularised GSTA (controller.gains.sign: smooth) under CVODE BDF, the
# setting docs/performance.md ("The GSTA in fast mode") gives for sweeps: the short run of a
# GSTA paper scenario (scripts/paper_short_run.sh, 2 s from a bent, moving state) must stay
# within atol 3e-5 (m, rad, m/s, rad/s; rtol 0) of the exact law's RK4 1e-4 s reference
# tests/data/SET_short/NAME.h5 on the states, the task signals and zeta_r. Measured: <= 1.2e-5
# on all four GSTA scenarios; a band 100 times wider (delta = 0.1 alpha_m, the largest the loader
# accepts) gives 6.4e-5 on fig3_gsta, so the bound tells a
# regularisation that follows the exact law from one that does not.
#
#   tests/gsta_regularised_regression.sh BIN NAME [SET]   (SET: paper, the default, or paper_restoring)
set -euo pipefail
[ $# -eq 2 ] || [ $# -eq 3 ] || { echo "usage: $0 BIN NAME [SET]" >&2; exit 2; }
bin=$1 name=$2 set=${3:-paper}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
reference="$root/tests/data/${set}_short/$name.h5"
[ -f "$reference" ] || { echo "no reference $reference" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The short run's settings (paper_short_run.sh), then the regularised law under CVODE: the
# command of docs/performance.md, delta = 1e-3 alpha_m on the base and joints.
"$bin" run "$root/scenarios/$set/$name.yaml" -o "$work/$name.h5" -q \
  --set duration_s=2 --set output.rate_hz=20 --set output.links=false \
  --set output.chunk_samples=64 \
  --set 'initial_state={joint_angles: [0.10, -0.08, 0.05, 0.0, 0.04, -0.06, 0.08, -0.05], velocity: [0.05, 0.02, -0.01, 0.0, 0.01, -0.02, 0.02, 0, 0, 0, 0, 0, 0, -0.02]}' \
  --set integrator.method=cvode_bdf --set integrator.max_order=2 \
  --set integrator.rtol=1e-5 --set integrator.atol=1e-7 \
  --set controller.gains.sign=smooth \
  --set 'controller.gains.sign_band=[5e-6, 5e-6, 5e-6, 5e-6, 5e-6, 5e-6, 5e-8, 5e-8, 5e-8, 5e-8, 5e-8, 5e-8, 5e-8, 5e-8]'
echo "== $name, sign: smooth under CVODE BDF, against the exact law's RK4 reference"
"$bin" compare "$work/$name.h5" "$reference" --rtol 0 --atol 3e-5 -q \
  --datasets /tasks /base /velocity /joints /control/zeta_ref
