#!/usr/bin/env bash
# The sliding_mode integrator on a paper GSTA closed loop against RK4 computed here: 4 s of
# scenarios/SET/NAME.yaml from a bent, moving state (not the regressions' one; both joint and
# base components of s start 100-400 alpha_m outside the dead band, so the reaching steps
# of docs/integrators.md are exercised, then the sliding motion), run once with RK4 at 1e-4 s
# and once with sliding_mode at 5e-3 s (G every 0.05 s). The task errors must agree within
# 1e-4 (m, rad; rtol 0), the issue's criterion; the velocities and joint rates within the fast
# regressions' rtol 1e-3 / atol 1e-4 (tests/paper_regression.sh). Without the reaching steps
# (integrator.reaching_ratio=0) the velocities and joint rates miss by up to 4e-3; the task
# errors stay within 1e-4 either way.
#
#   tests/sliding_mode_closed_loop.sh BIN NAME [SET [--set ...]]
# SET: paper (the default) or paper_restoring; further arguments go to the sliding_mode run.
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: $0 BIN NAME [SET [--set ...]]" >&2; exit 2; }
bin=$1 name=$2 set=${3:-paper}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

common=(--set duration_s=4 --set output.rate_hz=20 --set output.links=false
  --set 'initial_state={joint_angles: [-0.06, 0.09, -0.04, 0.03, -0.05, 0.07, -0.02, 0.06], velocity: [-0.03, 0.01, 0.02, 0.0, -0.015, 0.01, -0.01, 0.005, -0.008, 0, 0.01, 0, -0.005, 0.008]}')
"$bin" run "$root/scenarios/$set/$name.yaml" -o "$work/rk4.h5" -q "${common[@]}" \
  --set integrator.method=rk4 --set integrator.step_s=1e-4
"$bin" run "$root/scenarios/$set/$name.yaml" -o "$work/sm.h5" -q "${common[@]}" \
  --set integrator.method=sliding_mode --set integrator.step_s=5e-3 \
  --set integrator.gain_interval_s=0.05 "${@:4}"
echo "== $set/$name, sliding_mode against RK4 1e-4 s: task errors"
"$bin" compare "$work/sm.h5" "$work/rk4.h5" --rtol 0 --atol 1e-4 -q --datasets /tasks
echo "== velocities and joint rates"
"$bin" compare "$work/sm.h5" "$work/rk4.h5" --rtol 1e-3 --atol 1e-4 -q \
  --datasets /velocity /joints/rate
