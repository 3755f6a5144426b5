#!/bin/bash
# Test of scripts/time_gsta_studies.sh on a reduced robustness study (--samples 1: 4 cases of
# 60 s each way, no fast study): it exits 0, its table has the two robustness rows with 4 runs
# and one GSTA run each and the ratio line; the variant study it wrote runs the GSTA on RK4 at the
# step asked for and every other controller with the shipped study's integrator (the run files'
# attributes, read with h5py), the shipped study its GSTA on sliding_mode; bad options exit 2.
#
# Usage: tests/test_time_gsta_studies.sh [AIAUV_SIM [PYTHON]]   (PYTHON with h5py and yaml; exit
# code 77, ctest's SKIP_RETURN_CODE, without them)
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
sim=${1:-${AIAUV_SIM:-$root/build/aiauv-sim}}
python=${2:-/usr/bin/python3}
script=$root/scripts/time_gsta_studies.sh
if ! "$python" -c 'import h5py, yaml' >/dev/null 2>&1; then
  echo "SKIP: $python lacks h5py or yaml"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

bash "$script" --bin "$sim" --samples 1 --jobs 2 --step 1e-3 --no-fast-study \
  --keep "$work/keep" > "$work/out.txt" 2> "$work/err.txt" ||
  { rc=$?; cat "$work/out.txt" "$work/err.txt"; fail "the script exited $rc"; }
cat "$work/out.txt"
grep -q '^| robustness, GSTA on sliding_mode (shipped) | 4 | [0-9.]* | 1 | [0-9.]* | [0-9.]* | completed 4 |$' \
  "$work/out.txt" || fail "no shipped row with 4 completed runs, 1 GSTA run"
grep -q '^| robustness, GSTA on RK4 0.001 s | 4 | [0-9.]* | 1 | [0-9.]* | [0-9.]* | completed 4 |$' \
  "$work/out.txt" || fail "no variant row with 4 completed runs, 1 GSTA run"
grep -q '^robustness, RK4 variant / shipped: CPU [0-9.]*x, the GSTA runs. CPU [0-9.]*x, wall [0-9.]*x$' \
  "$work/out.txt" || fail "no ratio line"
grep -q 'fast study' "$work/out.txt" && fail "a fast study row despite --no-fast-study"

"$python" - "$work/keep" <<'PY' || fail "the cases' integrators"
import glob, sys
import h5py
keep = sys.argv[1]
def integrators(d):
    out = {}
    for p in sorted(glob.glob(f"{keep}/{d}/runs/case_*.h5")):
        with h5py.File(p, "r") as f:
            a = f.attrs
            step = float(a["integrator_step_s"]) if "integrator_step_s" in a else None
            out[str(a["controller"])] = (str(a["integrator"]), step)
    return out
shipped, variant = integrators("shipped"), integrators("variant")
print("shipped:", shipped, "\nvariant:", variant)
assert sorted(shipped) == ["feedback_linearisation", "gsta", "pid", "smc"], shipped
assert shipped["gsta"][0] == "sliding_mode", shipped
assert variant["gsta"] == ("rk4", 1e-3), variant
for c in ("feedback_linearisation", "pid", "smc"):
    assert variant[c] == shipped[c] and shipped[c][0] == "cvode_bdf", (c, shipped, variant)
PY

for bad in "--jobs 0" "--samples x" "--step abc" "--frobnicate"; do
  # shellcheck disable=SC2086
  bash "$script" --bin "$sim" $bad > /dev/null 2>&1
  rc=$?
  [ "$rc" = 2 ] || fail "'$bad' exited $rc, not 2"
done
bash "$script" --bin "$work/none" > /dev/null 2>&1
[ $? = 2 ] || fail "a missing simulator did not exit 2"
echo "PASS"
