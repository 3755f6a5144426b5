#!/usr/bin/env bash
# Soak test of `aiauv-sim sweep` (docs/sweeps.md, "Soak test"): a study of N cases (default 400)
# is run once undisturbed, and once under random SIGKILLs of its workers and of the sweep
# itself, resumed after every kill until it finishes on its own. It passes when
#   - the collected table (summary.csv) of the disturbed run is bit-identical to the
#     undisturbed one, and every case completed;
#   - no case ever ran in two processes at once (a watcher samples the running workers every
#     50 ms), and no worker outlived a killed sweep;
#   - no temporary output (runs/*.h5.tmp-PID) is left.
#
#   scripts/soak_sweep.sh [--cases N] [--jobs J] [--kills K] [--seed S] [--keep DIR]
#
# --kills K stops disturbing after K kills (default: N / 10; fewer when the study finishes
# first); --seed S seeds the kill times
# and targets (bash's RANDOM); --keep DIR works in DIR and leaves it (default: a temporary
# directory, removed). Environment: AIAUV_SIM (default build/aiauv-sim). Exit 0 on success,
# 1 on a failed check, 2 on a bad command line. A 400-case run takes about 3 min on 2 cores.
set -euo pipefail

root_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
sim=${AIAUV_SIM:-$root_dir/build/aiauv-sim}
cases=400 jobs=2 kills="" seed=1 keep=""
while [ $# -gt 0 ]; do
  case $1 in
    --cases) cases=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --kills) kills=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --keep) keep=$2; shift 2 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) echo "soak_sweep: unknown argument '$1' (--help)" >&2; exit 2 ;;
  esac
done
for v in "$cases" "$jobs" "$seed" ${kills:+"$kills"}; do
  [[ $v =~ ^[0-9]+$ ]] || { echo "soak_sweep: '$v' is not a non-negative integer" >&2; exit 2; }
done
[ "$cases" -ge 2 ] || { echo "soak_sweep: --cases must be at least 2" >&2; exit 2; }
kills=${kills:-$(( cases / 10 ))}
RANDOM=$seed

if [ -n "$keep" ]; then
  work=$keep
  mkdir -p "$work"
else
  work=$(mktemp -d)
fi
watcher=""
cleanup() {
  [ -n "$watcher" ] && kill "$watcher" 2>/dev/null || true
  [ -z "$keep" ] && rm -rf "$work"
}
trap cleanup EXIT

fail() {
  echo "soak_sweep: FAIL: $*" >&2
  exit 1
}

# 20 x (cases / 20) grid points of 1 s of the open-loop example (about 0.3 s of CPU a case).
rows=$(( cases >= 20 ? 20 : cases ))
cols=$(( (cases + rows - 1) / rows ))
cat > "$work/soak.yaml" <<EOF
name: soak
scenario: $root_dir/scenarios/examples/open_loop_surge.yaml
set: {duration_s: 1.0, output.rate_hz: 20}
axes:
  - {key: integrator.step_s, linspace: [1.0e-3, 2.0e-3, $rows]}
  - {key: 'open_loop.thrust_n[0].value[3]', linspace: [0, 40, $cols]}
EOF
total=$(( rows * cols ))

echo "soak_sweep: $total cases, --jobs $jobs, up to $kills kills, seed $seed, in $work"
start=$(date +%s)
"$sim" sweep "$work/soak.yaml" -o "$work/reference" --jobs "$jobs" 2>"$work/reference.log" ||
  fail "the undisturbed sweep failed (log: $work/reference.log)"
echo "soak_sweep: undisturbed run done in $(( $(date +%s) - start )) s"

# The running workers of the disturbed study: "aiauv-sim run DIR/cases/case_NNNN.yaml -o ...".
# The pattern's [c] keeps it from matching the command line of a pgrep that searches for it.
dir=$work/soak
workers() { pgrep "$@" -f " run $dir/[c]ases/case_[0-9]+\.yaml -o " || true; }

# Every 50 ms: the case files of the running workers; a case twice is a failure.
(
  while :; do
    dup=$(workers -a | grep -o 'case_[0-9]*\.yaml' | sort | uniq -d)
    if [ -n "$dup" ]; then
      echo "$dup" >> "$work/duplicates"
    fi
    sleep 0.05
  done
) &
watcher=$!

done_kills=0 refused=0 rounds=0 worker_kills=0 parent_kills=0
while :; do
  rounds=$(( rounds + 1 ))
  "$sim" sweep "$work/soak.yaml" -o "$dir" --jobs "$jobs" 2>>"$work/soak.log" &
  sweep_pid=$!
  # Every 0.1 ... 0.9 s while it runs: SIGKILL a worker (2 in 3; the sweep goes on) or the
  # sweep itself (1 in 3; the next round resumes it).
  while [ "$done_kills" -lt "$kills" ] && kill -0 "$sweep_pid" 2>/dev/null; do
    sleep "0.$(( RANDOM % 9 + 1 ))"
    kill -0 "$sweep_pid" 2>/dev/null || break
    done_kills=$(( done_kills + 1 ))
    if [ $(( RANDOM % 3 )) -eq 0 ]; then
      kill -KILL "$sweep_pid" 2>/dev/null && parent_kills=$(( parent_kills + 1 ))
      break
    fi
    # While the sweep plans or resumes no worker runs yet: wait for one; a worker that ended
    # between the look and the kill is replaced by another.
    for _ in $(seq 50); do
      mapfile -t running < <(workers)
      if [ "${#running[@]}" -gt 0 ] &&
        kill -KILL "${running[$(( RANDOM % ${#running[@]} ))]}" 2>/dev/null; then
        worker_kills=$(( worker_kills + 1 ))
        break
      fi
      kill -0 "$sweep_pid" 2>/dev/null || break
      sleep 0.1
    done
  done
  set +e
  wait "$sweep_pid"
  rc=$?
  set -e
  if [ "$rc" -eq 137 ]; then
    # The sweep was killed: none of its workers may outlive it (PR_SET_PDEATHSIG).
    for _ in $(seq 50); do
      [ -z "$(workers)" ] && break
      sleep 0.1
    done
    [ -z "$(workers)" ] || fail "a worker outlived its killed sweep: $(workers -a)"
    continue
  fi
  if [ "$rc" -eq 4 ] && grep -q "another sweep is working" "$work/soak.log"; then
    refused=$(( refused + 1 ))  # a worker of the killed sweep still held the lock
    sed -i 's/another sweep is working/(refused by the lock)/' "$work/soak.log"
    sleep 0.1
    continue
  fi
  # A killed worker fails its case (exit 1) without an output: the next sweep runs it again.
  if [ "$rc" -eq 1 ]; then
    grep -q "killed by SIGKILL" "$dir/manifest.csv" ||
      fail "the sweep failed (exit 1) without a killed worker; log: $work/soak.log"
    continue
  fi
  [ "$rc" -eq 0 ] || fail "the sweep exited $rc; log: $work/soak.log"
  break  # the study finished on its own
done
kill "$watcher" 2>/dev/null || true
wait "$watcher" 2>/dev/null || true
watcher=""

[ -s "$work/duplicates" ] && fail "cases ran twice at once: $(sort -u "$work/duplicates" | tr '\n' ' ')"
leftover=$(find "$dir/runs" -name '*.tmp-*' | head -3)
[ -z "$leftover" ] || fail "temporary outputs left: $leftover"
completed=$(grep -c ',completed,' "$dir/summary.csv" || true)
[ "$completed" -eq "$total" ] || fail "$completed of $total cases completed"
cmp -s "$dir/summary.csv" "$work/reference/summary.csv" ||
  fail "the collected tables differ: diff $dir/summary.csv $work/reference/summary.csv"
echo "soak_sweep: PASS: $total cases, $rounds sweeps, $worker_kills workers and $parent_kills" \
  "sweeps killed, $refused starts refused by the lock, summary.csv bit-identical," \
  "$(( $(date +%s) - start )) s"
