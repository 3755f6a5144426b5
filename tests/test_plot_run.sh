#!/bin/sh
# Test of scripts/plot_run.py: it plots a small run file (exit 0, a non-empty PNG), an open-loop
# run (no tasks), an overlay of two runs with --label, and exits 2 on a missing file, on a file
# that is not HDF5 and on bad overlay arguments; angles that cross +-pi are unwrapped and the
# thrust axis follows the data (tests/test_plot_run_angles.py).
#
# Usage: tests/test_plot_run.sh [AIAUV_SIM [PYTHON]]
#   AIAUV_SIM  the aiauv-sim binary that writes the run file (default: $AIAUV_SIM, else
#              build/aiauv-sim of this source tree); for ctest: $<TARGET_FILE:aiauv-sim>
#   PYTHON     interpreter with numpy, matplotlib and (for the synthetic file of
#              test_plot_run_angles.py) h5py (default: $PLOT_PYTHON, else /usr/bin/python3,
#              which has them on the development machine)
# plot_run.py reads the runs through the package aiauv built next to AIAUV_SIM (docs/python.md).
# Exit code 77 (ctest SKIP_RETURN_CODE) when the interpreter lacks one of the three packages.

set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
sim=${1:-${AIAUV_SIM:-$root/build/aiauv-sim}}
python=${2:-${PLOT_PYTHON:-/usr/bin/python3}}
script=$root/scripts/plot_run.py

if ! "$python" -c 'import h5py, numpy, matplotlib' >/dev/null 2>&1; then
    echo "SKIP: $python lacks h5py, numpy or matplotlib"
    exit 77
fi
if [ ! -x "$sim" ]; then
    echo "FAIL: no aiauv-sim binary at $sim"
    exit 1
fi
export AIAUV_SIM=$sim  # scripts/find_aiauv.py: the package aiauv of the simulator's build tree

work=$(mktemp -d "${TMPDIR:-/tmp}/test_plot_run.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT INT TERM
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# A short kinematic-only run: it has the three tasks, the model names and the thrust limits.
if ! "$sim" run "$root/scenarios/kinematic/paper_tasks_kinematic_only.yaml" \
        --set duration_s=2 --set output.rate_hz=10 -o "$work/run.h5" -q; then
    echo "FAIL: aiauv-sim could not write the run file"
    exit 1
fi

# 1. A run file: exit 0, the default output RUN.png next to it, non-empty and a PNG.
"$python" "$script" "$work/run.h5" >"$work/out.txt" 2>&1
rc=$?
[ "$rc" -eq 0 ] || { fail "plot_run.py RUN.h5 exited $rc"; cat "$work/out.txt"; }
if [ -s "$work/run.png" ]; then
    magic=$(od -An -c -N4 "$work/run.png" | tr -d ' ')
    [ "$magic" = '211PNG' ] || fail "run.png is not a PNG (starts with '$magic')"
else
    fail "run.png missing or empty"
fi

# 2. -o, --tmin/--tmax and --dpi.
"$python" "$script" "$work/run.h5" -o "$work/window.png" --tmin 0.5 --tmax 1.5 --dpi 50 \
    >"$work/out.txt" 2>&1
rc=$?
[ "$rc" -eq 0 ] || { fail "plot_run.py -o --tmin --tmax --dpi exited $rc"; cat "$work/out.txt"; }
[ -s "$work/window.png" ] || fail "window.png missing or empty"

# 3. A missing file: exit 2 with a message, no figure.
"$python" "$script" "$work/missing.h5" -o "$work/missing.png" >"$work/out.txt" 2>&1
rc=$?
[ "$rc" -eq 2 ] || fail "missing file: exit code $rc, expected 2"
grep -q "no such file" "$work/out.txt" || fail "missing file: no 'no such file' message"
[ ! -e "$work/missing.png" ] || fail "missing file: a figure was written"

# 4. A file that is not HDF5: exit 2.
echo "not an HDF5 file" >"$work/text.h5"
"$python" "$script" "$work/text.h5" -o "$work/text.png" >"$work/out.txt" 2>&1
rc=$?
[ "$rc" -eq 2 ] || fail "non-HDF5 file: exit code $rc, expected 2"

is_png() { [ -s "$1" ] && [ "$(od -An -c -N4 "$1" | tr -d ' ')" = '211PNG' ]; }

# 5. An open-loop run (no tasks): the base's trajectory and velocities.
if "$sim" run "$root/scenarios/examples/open_loop_surge.yaml" --set duration_s=1 \
        --set output.rate_hz=10 -o "$work/open.h5" -q; then
    "$python" "$script" "$work/open.h5" -o "$work/open.png" >"$work/out.txt" 2>&1
    rc=$?
    [ "$rc" -eq 0 ] || { fail "open-loop run: exit $rc"; cat "$work/out.txt"; }
    is_png "$work/open.png" || fail "open-loop run: no PNG"
else
    fail "aiauv-sim could not write the open-loop run"
fi

# 6. Another task stack: a joint task and a position task, one panel each.
cat >"$work/joints.yaml" <<EOF
name: joint_and_position
robot: $root/configs/robots/eelume_table1.yaml
controller: {type: kinematic_only}
duration_s: 1
integrator: {method: rk4, step_s: 0.01}
output: {rate_hz: 10, links: false}
kinematic_control:
  coordinate_link: link5
  tasks:
    - {name: head_height, type: link_position, link: link9, position_frame: inertial,
       components: [z], gain: [0.5], priority: 1, setpoints: [{time_s: 0, value: [0.1]}]}
    - {name: bend, type: joint_configuration, components: [joint4, joint2], gain: [0.5, 0.5],
       priority: 2, setpoints: [{time_s: 0, value: [0.2, -0.1]}]}
EOF
if "$sim" run "$work/joints.yaml" -o "$work/joints.h5" -q; then
    "$python" "$script" "$work/joints.h5" -o "$work/joints.png" >"$work/out.txt" 2>&1
    rc=$?
    [ "$rc" -eq 0 ] || { fail "joint-task run: exit $rc"; cat "$work/out.txt"; }
    is_png "$work/joints.png" || fail "joint-task run: no PNG"
else
    fail "aiauv-sim could not write the joint-task run"
fi

# 7. An overlay of two runs (one of them open loop) with a label per run.
"$python" "$script" "$work/run.h5" "$work/open.h5" --label kinematic --label "open loop" \
    -o "$work/overlay.png" >"$work/out.txt" 2>&1
rc=$?
[ "$rc" -eq 0 ] || { fail "overlay: exit $rc"; cat "$work/out.txt"; }
is_png "$work/overlay.png" || fail "overlay: no PNG"

# 8. Bad overlay arguments: a --label count that does not match, several runs without -o.
"$python" "$script" "$work/run.h5" "$work/open.h5" --label one -o "$work/bad.png" \
    >"$work/out.txt" 2>&1
rc=$?
[ "$rc" -eq 2 ] || fail "one --label for two runs: exit code $rc, expected 2"
"$python" "$script" "$work/run.h5" "$work/open.h5" >"$work/out.txt" 2>&1
rc=$?
[ "$rc" -eq 2 ] || fail "two runs without -o: exit code $rc, expected 2"
[ ! -e "$work/bad.png" ] || fail "bad arguments: a figure was written"

# 9. An overlay naming a missing file: exit 2, no figure.
"$python" "$script" "$work/run.h5" "$work/missing.h5" -o "$work/partial.png" \
    >"$work/out.txt" 2>&1
rc=$?
[ "$rc" -eq 2 ] || fail "overlay with a missing file: exit code $rc, expected 2"
[ ! -e "$work/partial.png" ] || fail "overlay with a missing file: a figure was written"

# 10. --each: one figure next to each run in one process; a missing file is reported and
#     skipped (exit 2), the others are still drawn; -o does not go with it.
rm -f "$work/run.png" "$work/open.png"
"$python" "$script" --each "$work/run.h5" "$work/missing.h5" "$work/open.h5" \
    >"$work/out.txt" 2>&1
rc=$?
[ "$rc" -eq 2 ] || fail "--each with a missing file: exit code $rc, expected 2"
grep -q "missing.h5: no such file" "$work/out.txt" || fail "--each: the missing file is not named"
is_png "$work/run.png" || fail "--each: no run.png"
is_png "$work/open.png" || fail "--each: no open.png after the missing file"
"$python" "$script" --each "$work/run.h5" -o "$work/x.png" >"$work/out.txt" 2>&1
rc=$?
[ "$rc" -eq 2 ] || fail "--each with -o: exit code $rc, expected 2"

# 11. Angles unwrapped across +-pi (orientation tasks only, not joint angles), the thrust axis
#     scaled to the data with the limit drawn or named off scale, a long status message whole
#     in the title: tests/test_plot_run_angles.py on synthetic data.
"$python" "$here/test_plot_run_angles.py" "$work" >"$work/out.txt" 2>&1
rc=$?
[ "$rc" -eq 0 ] || { fail "test_plot_run_angles.py exited $rc"; cat "$work/out.txt"; }

# 12. --thrust-scale: the axis holding the limits on request; a wrong value is a usage error.
"$python" "$script" "$work/run.h5" -o "$work/limits.png" --thrust-scale limits \
    >"$work/out.txt" 2>&1
rc=$?
[ "$rc" -eq 0 ] || { fail "--thrust-scale limits: exit $rc"; cat "$work/out.txt"; }
is_png "$work/limits.png" || fail "--thrust-scale limits: no PNG"
"$python" "$script" "$work/run.h5" -o "$work/bad.png" --thrust-scale wide >"$work/out.txt" 2>&1
rc=$?
[ "$rc" -eq 2 ] || fail "--thrust-scale wide: exit code $rc, expected 2"

if [ "$failures" -ne 0 ]; then
    echo "$failures check(s) failed"
    exit 1
fi
echo "PASS"
exit 0
