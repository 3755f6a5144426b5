#!/usr/bin/env bash
# A study through scripts/slurm_sweep.sbatch on a real, private, single-node Slurm (docs/sweeps.md,
# "Testing on a real Slurm"):
#  1. starts munged, slurmctld and slurmd on this machine without systemd, everything (key,
#     sockets, state, spool, logs, slurm.conf) in one temporary directory, on free TCP ports, so
#     that it touches no Slurm or munge the machine may run;
#  2. plans a 6-case study (`sweep --plan`) and submits it with `sbatch --wait --array=1-3%2`
#     (two cases per task, at most two tasks at once); cancels task 1 with `scancel` while its
#     first case runs, and checks that the case was stopped mid-run (its file says interrupted)
#     and the task's second case never started;
#  3. resubmits the same array: the finished cases are skipped, the cancelled task's two run;
#  4. collects (`sweep --collect`) and compares summary.csv byte for byte with a `--jobs 2` run of
#     the same study;
#  5. stops the daemons, on failure too (an EXIT trap), and prints their logs when it fails.
#
#   tests/slurm/real_slurm_test.sh BIN            (BIN: the aiauv-sim binary)
#
# Exit code 77 (ctest SKIP_RETURN_CODE) when the machine does not allow it: not root, or munge or
# Slurm not installed (scripts/setup.sh installs slurm-wlm and munge). About 1 min.
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: $0 BIN" >&2; exit 2; }
bin=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)

skip() { echo "real_slurm_test: SKIPPED: $*"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "needs root to start munged, slurmctld and slurmd (run as root)"
for tool in munged slurmctld slurmd sbatch scancel squeue sinfo /usr/bin/python3; do
  command -v "$tool" >/dev/null 2>&1 ||
    skip "$tool not found (scripts/setup.sh installs the packages munge and slurm-wlm)"
done

fail() { echo "real_slurm_test: FAILED: $*" >&2; exit 1; }

# A short path: the munge socket's path must fit in a sockaddr_un (108 bytes).
tmp=$(mktemp -d /tmp/aiauv-slurm.XXXXXX)
pids=()
cleanup() {
  local rc=$?
  set +e
  if [ -n "${SLURM_CONF:-}" ] && [ -f "$SLURM_CONF" ]; then
    scancel --quiet --user=root >/dev/null 2>&1
  fi
  # slurmd, then slurmctld, then munged (the reverse of their start).
  local i
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
    kill "${pids[i]}" 2>/dev/null
    for _ in $(seq 50); do kill -0 "${pids[i]}" 2>/dev/null || break; sleep 0.1; done
    kill -9 "${pids[i]}" 2>/dev/null
    wait "${pids[i]}" 2>/dev/null
  done
  if [ $rc -ne 0 ] && [ $rc -ne 77 ]; then
    for f in "$tmp"/log/*.log "$tmp"/study/slurm-*.out; do
      [ -f "$f" ] && { echo "---- $f (last 40 lines)"; tail -n 40 "$f"; }
    done
  fi
  rm -rf "$tmp"
  exit $rc
}
trap cleanup EXIT
trap 'exit 143' TERM
trap 'exit 130' INT

mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool" "$tmp/log" "$tmp/study"
chmod 700 "$tmp/munge"

# --- munge: a private key and socket ---------------------------------------------------------
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
socket=$tmp/munge/munge.socket
munged --foreground --force --socket="$socket" --key-file="$tmp/munge/munge.key" \
  --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/munged.seed" \
  --log-file="$tmp/log/munged.log" >>"$tmp/log/munged.log" 2>&1 &
pids+=($!)
for _ in $(seq 100); do [ -S "$socket" ] && break; sleep 0.1; done
[ -S "$socket" ] || fail "munged did not create its socket $socket"

# --- slurm.conf: one node (this machine, as slurmd -C sees it), no accounting, no cgroups ----
read -r ctld_port slurmd_port < <(/usr/bin/python3 -c '
import socket
ss = [socket.socket() for _ in range(2)]
for s in ss: s.bind(("127.0.0.1", 0))
print(*[s.getsockname()[1] for s in ss])')
node_line=$(slurmd -C | head -n 1)
case $node_line in NodeName=*) ;; *) fail "slurmd -C gave no node line: $node_line" ;; esac
host=${node_line#NodeName=}
host=${host%% *}
export SLURM_CONF=$tmp/slurm.conf
cat >"$SLURM_CONF" <<EOF
ClusterName=aiauvtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
KillWait=10
MaxArraySize=1001
$node_line NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=aiauv Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF

slurmctld -D -f "$SLURM_CONF" >>"$tmp/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" >>"$tmp/log/slurmd.out" 2>&1 &
pids+=($!)
state=
for _ in $(seq 300); do
  state=$(sinfo -h -o %T 2>/dev/null | head -n 1) || true
  [ "$state" = idle ] && break
  sleep 0.1
done
[ "$state" = idle ] || fail "the node did not come up idle within 30 s (sinfo: '$state')"
echo "real_slurm_test: munged, slurmctld (port $ctld_port) and slurmd (port $slurmd_port) up after ${SECONDS} s"

# --- the study: 6 cases of about 2.5 s each (fixed-step RK4 at 1e-4 s) -----------------------
cd "$tmp/study"
cat >study.yaml <<EOF
name: slurm_test
scenario: $root/scenarios/paper/fig2_smc.yaml
set: {duration_s: 20, output.rate_hz: 10}
axes:
  - {key: controller.gains.phi, values: [0.03, 0.05, 0.07, 0.09, 0.11, 0.13]}
EOF
"$bin" sweep study.yaml --plan planned >plan.log 2>&1 || { cat plan.log; fail "sweep --plan"; }
[ "$(wc -l <planned/jobs.txt)" -eq 6 ] || fail "the plan has not 6 cases"

submit() {  # submit OUT_FILE: the array, waiting for its end; prints the job id into OUT_FILE
  sbatch --parsable --wait --array=1-3%2 --export=ALL,CASES_PER_TASK=2 \
    --output="$tmp/study/slurm-%A_%a.out" "$root/scripts/slurm_sweep.sbatch" "$tmp/study/planned" \
    >"$1" 2>"$1.err"
}
status_of() {  # status_of CASE_NUMBER: the status attribute of its output, or "missing"
  local f
  f=$(printf 'planned/runs/case_%04d.h5' "$1")
  if [ -f "$f" ]; then
    "$bin" summary "$f" --format csv --columns status | tail -n 1
  else
    echo missing
  fi
}

# First submission; task 1 is cancelled while its first case runs.
submit first.id &
first_sbatch=$!
job=
for _ in $(seq 300); do
  [ -s first.id ] && { job=$(cut -d';' -f1 first.id); break; }
  sleep 0.1
done
[ -n "$job" ] || fail "sbatch printed no job id: $(cat first.id.err 2>/dev/null)"
running=
for _ in $(seq 600); do
  compgen -G 'planned/runs/case_0001.h5.tmp-*' >/dev/null && { running=1; break; }
  sleep 0.1
done
[ -n "$running" ] || fail "case 1 did not start within 60 s"
sleep 0.5  # inside the case, which takes seconds
scancel "${job}_1"
first_rc=0
wait "$first_sbatch" || first_rc=$?
echo "real_slurm_test: first array (job $job) ended, sbatch --wait exit status $first_rc, at ${SECONDS} s"
[ "$first_rc" -ne 0 ] || fail "sbatch --wait reported success for an array with a cancelled task"
[ "$(status_of 1)" = interrupted ] || fail "case 1 is '$(status_of 1)', not interrupted by scancel"
[ "$(status_of 2)" = missing ] || fail "case 2 of the cancelled task ran ('$(status_of 2)')"
for c in 3 4 5 6; do
  [ "$(status_of $c)" = completed ] || fail "case $c is '$(status_of $c)' after the first array"
done

# Resubmission: only the cancelled task's cases run again.
submit second.id || fail "the resubmitted array failed: $(cat second.id.err)"
job2=$(cut -d';' -f1 second.id)
for c in 1 2 3 4 5 6; do
  [ "$(status_of $c)" = completed ] || fail "case $c is '$(status_of $c)' after the resubmission"
done
grep -q 'case_0001.h5 is done' "slurm-${job2}_1.out" && fail "case 1 was not rerun"
for t in 2 3; do
  [ "$(grep -c 'is done (completed), skipped' "slurm-${job2}_$t.out")" -eq 2 ] ||
    fail "task $t of the resubmission did not skip its two finished cases"
done

echo "real_slurm_test: resubmitted array (job $job2) ended at ${SECONDS} s"
"$bin" sweep --collect planned >collect.log 2>&1 || { cat collect.log; fail "sweep --collect"; }
"$bin" sweep study.yaml -o local --jobs 2 >local.log 2>&1 || { cat local.log; fail "sweep --jobs 2"; }
if ! cmp planned/summary.csv local/summary.csv; then
  diff planned/summary.csv local/summary.csv | head -n 20
  fail "the table collected from Slurm differs from the --jobs 2 run's"
fi
echo "real_slurm_test: the collected table equals the --jobs 2 run's ($(($(wc -l <local/summary.csv) - 1)) cases), in ${SECONDS} s"
