#!/bin/bash
# Test of scripts/work_precision.sh on 0.2 s of the restoring set's GSTA scenario named as
# SET/NAME (paper_restoring/fig3_gsta) beside a nominal one: the runs are of the scenario files of
# their set (each run file's scenario_file), the table has a row per setting of each with the
# exact law's BDF run failed and the sliding_mode run completed, the figure is written (with
# matplotlib), a rerun does no run again, and an unknown SET/NAME exits with its path.
#
# Usage: tests/test_work_precision.sh [AIAUV_SIM [PYTHON]]   (PYTHON with h5py and numpy; exit
# code 77, ctest's SKIP_RETURN_CODE, without them)
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
sim=${1:-${AIAUV_SIM:-$root/build/aiauv-sim}}
python=${2:-/usr/bin/python3}
if ! "$python" -c 'import h5py, numpy' >/dev/null 2>&1; then
  echo "SKIP: $python lacks h5py or numpy"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
export AIAUV_SIM="$sim"
args=(--bin "$sim" --out "$work/wp" --duration 0.2 --ref-step 1e-4 --rk4-steps 5e-4
      --rtols 1e-6 --sm-steps 5e-3 --scenarios fig8_gsta_table3,paper_restoring/fig3_gsta)

"$python" "$root/scripts/work_precision.py" "${args[@]}" > "$work/out.txt" 2>&1 ||
  { rc=$?; cat "$work/out.txt"; fail "exit $rc"; }
cat "$work/out.txt"
for row in '| fig8_gsta_table3 | rk4 h=0.0005 | completed |' \
           '| fig8_gsta_table3 | bdf rtol=1e-06 | \*\*failed' \
           '| fig8_gsta_table3 | sm h=0.005 | completed |' \
           '| paper_restoring/fig3_gsta | rk4 h=0.0005 | completed |' \
           '| paper_restoring/fig3_gsta | bdf rtol=1e-06 | \*\*failed' \
           '| paper_restoring/fig3_gsta | sm h=0.005 | completed |'; do
  grep -q "^$row" "$work/wp/table.md" || fail "no row '$row'"
done
[ "$(grep -c ' | completed | \| | \*\*failed ' "$work/wp/table.md")" = 6 ] || fail "not 6 rows"
"$python" - "$work/wp/runs" <<'PY' || fail "the runs' scenario files"
import glob, os, sys
import h5py
runs = sorted(glob.glob(os.path.join(sys.argv[1], "*.h5")))
assert len(runs) == 8, runs
for p in runs:
    with h5py.File(p, "r") as f:
        scenario = f.attrs["scenario_file"]
    want = ("scenarios/paper_restoring/fig3_gsta.yaml" if os.path.basename(p).startswith(
        "paper_restoring_fig3_gsta__") else "scenarios/paper/fig8_gsta_table3.yaml")
    assert str(scenario).endswith(want), (p, scenario)
PY
if "$python" -c 'import matplotlib' >/dev/null 2>&1; then
  [ -s "$work/wp/work_precision.png" ] || fail "no figure"
fi
before=$(stat -c %Y "$work"/wp/runs/*.h5 | sort | tail -1)
"$python" "$root/scripts/work_precision.py" "${args[@]}" > /dev/null 2>&1 || fail "the rerun"
after=$(stat -c %Y "$work"/wp/runs/*.h5 | sort | tail -1)
[ "$before" = "$after" ] || fail "the rerun ran again"

"$python" "$root/scripts/work_precision.py" --bin "$sim" --out "$work/bad" \
  --scenarios paper_restoring/nothing > "$work/bad.txt" 2>&1
[ $? = 1 ] || fail "an unknown SET/NAME did not exit 1"
grep -q "no scenario scenarios/paper_restoring/nothing.yaml" "$work/bad.txt" || fail "its message"
echo "PASS"
