#!/usr/bin/env bash
# The short version of a paper scenario that the regression tests run and compare with the
# references in tests/data/paper_short/ (used by tests/paper_regression.sh and
# scripts/update_references.sh, so that both always run exactly the same thing).
#
#   scripts/paper_short_run.sh BIN scenarios/paper/fig2_smc.yaml OUT.h5
#
# 2 s of the scenario, unchanged otherwise (integrator, gains, allocation), from a bent and
# moving initial state so that every controller has work to do at once (the paper's schedule
# only starts moving at 10 s), at 20 Hz without the per-link datasets.
set -euo pipefail
[ $# -eq 3 ] || { echo "usage: $0 BIN SCENARIO.yaml OUT.h5" >&2; exit 2; }
bin=$1 scenario=$2 out=$3
"$bin" run "$scenario" -o "$out" -q \
  --set duration_s=2 \
  --set output.rate_hz=20 \
  --set output.links=false \
  --set output.chunk_samples=64 \
  --set 'initial_state={joint_angles: [0.10, -0.08, 0.05, 0.0, 0.04, -0.06, 0.08, -0.05], velocity: [0.05, 0.02, -0.01, 0.0, 0.01, -0.02, 0.02, 0, 0, 0, 0, 0, 0, -0.02]}' || rc=$?
# A run that ends "failed" (exit 1) is a result to compare like any other; other codes are errors.
rc=${rc:-0}
[ "$rc" = 0 ] || [ "$rc" = 1 ] || exit "$rc"
