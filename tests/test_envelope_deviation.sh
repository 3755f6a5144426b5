#!/bin/sh
# Test of scripts/envelope_deviation.py: a short run file and copies of it whose task errors
# are shifted by known amounts (h5py) as references and runs. With references at +0 and
# +1e-3 (one component of one task), a run at +5e-4 lies inside their envelope (distance 0,
# exit 0), one at +1.05e-3 outside by 5e-5 (within --tol 1e-4: exit 0), one at +1.3e-3 outside
# by 3e-4 (exit 1) and one at -2e-4 outside by 2e-4 (exit 1, below the minimum); against the
# first reference alone each distance is the shift itself. Different output times exit 2.
#
# Usage: tests/test_envelope_deviation.sh [AIAUV_SIM [PYTHON]]   (PYTHON with h5py and numpy;
# exit code 77, ctest's SKIP_RETURN_CODE, without them)
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
sim=${1:-${AIAUV_SIM:-$root/build/aiauv-sim}}
python=${2:-/usr/bin/python3}
script=$root/scripts/envelope_deviation.py
if ! "$python" -c 'import h5py, numpy' >/dev/null 2>&1; then
  echo "SKIP: $python lacks h5py or numpy"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export AIAUV_SIM="$sim"
"$sim" run "$root/scenarios/paper/fig4_pid.yaml" -o "$work/base.h5" -q --set duration_s=0.5 \
  --set output.links=false || { echo "FAIL: the base run"; exit 1; }
# NAME SHIFT [TIME_SHIFT]: a copy with /tasks/<first task>/error[:, 0] + SHIFT.
shifted() {
  "$python" - "$work/base.h5" "$work/$1.h5" "$2" "${3:-0}" <<'PY' || exit 1
import shutil, sys
import h5py
src, dst, shift, dt = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
shutil.copyfile(src, dst)
with h5py.File(dst, "r+") as f:
    task = sorted(f["/tasks"].keys())[0]
    e = f[f"/tasks/{task}/error"]
    data = e[...]
    data[:, 0] += shift
    e[...] = data
    if dt:
        f["/time"][...] = f["/time"][...] + dt
PY
}
shifted ref0 0
shifted ref1 1e-3
shifted inside 5e-4
shifted near 1.05e-3
shifted above 1.3e-3
shifted below -2e-4
shifted late 0 1e-3
fail=0
# expect NAME CODE DISTANCE: exit code and the distance outside the envelope of ref0, ref1.
expect() {
  out=$("$python" "$script" "$work/$1.h5" "$work/ref0.h5" "$work/ref1.h5" 2>&1)
  code=$?
  if [ "$code" != "$2" ]; then
    echo "FAIL: $1 exits $code, expected $2: $out"
    fail=1
    return
  fi
  [ -z "$3" ] && return
  got=$(printf '%s\n' "$out" | sed -n 's/.*outside the envelope of 2 \([^ ]*\) .*/\1/p')
  if ! "$python" -c "import sys; sys.exit(0 if abs(float('$got') - $3) <= 1e-9 else 1)"; then
    echo "FAIL: $1 lies $got outside the envelope, expected $3: $out"
    fail=1
  fi
}
expect inside 0 0
expect near 0 5e-5
expect above 1 3e-4
expect below 1 2e-4
expect late 2 ""
# One reference: the distance is the shift.
out=$("$python" "$script" "$work/above.h5" "$work/ref0.h5")
code=$?
got=$(printf '%s\n' "$out" | sed -n 's/.*outside the envelope of 1 \([^ ]*\) .*/\1/p')
if [ "$code" != 1 ] || ! "$python" -c "import sys; sys.exit(0 if abs(float('$got') - 1.3e-3) <= 1e-9 else 1)"; then
  echo "FAIL: against one reference: exit $code, $out"
  fail=1
fi
[ "$fail" = 0 ] && echo "PASS: envelope_deviation.py"
exit "$fail"
