#!/usr/bin/env bash
# A study planned by `aiauv-sim sweep STUDY.yaml --plan DIR`, run as a Slurm job array: array
# task i runs the lines (i-1)*K+1 ... i*K of DIR/jobs.txt (one case per line), K =
# CASES_PER_TASK (default 1). Submit (docs/sweeps.md):
#
#   n=$(wc -l < DIR/jobs.txt)
#   sbatch --array=1-$n scripts/slurm_sweep.sbatch DIR                       # one case per task
#   sbatch --array=1-$(( (n + 9) / 10 )) --export=ALL,CASES_PER_TASK=10 scripts/slurm_sweep.sbatch DIR
#   aiauv-sim sweep --collect DIR                                            # afterwards
#
# A case whose output already says completed or failed is skipped (a resubmitted array resumes).
# Exit status: that of the last failing case, 0 when every case of the task completed; 2 for a
# task id or CASES_PER_TASK that is not a positive integer, or a task beyond the last case.
#SBATCH --job-name=aiauv-sweep
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
#SBATCH --output=slurm-%A_%a.out
set -uo pipefail

dir=${1:?usage: slurm_sweep.sbatch STUDY_DIR (written by aiauv-sim sweep --plan)}
task=${SLURM_ARRAY_TASK_ID:?SLURM_ARRAY_TASK_ID is not set: submit with sbatch --array}
per_task=${CASES_PER_TASK:-1}
jobs="$dir/jobs.txt"
[ -f "$jobs" ] || { echo "slurm_sweep: $jobs not found (plan the study with sweep --plan)" >&2; exit 2; }

# Both are checked as text before any arithmetic: bash evaluates a variable's value inside $(( ))
# as an expression, so a crafted value could run a command.
positive='^[1-9][0-9]{0,8}$'
[[ $task =~ $positive ]] || {
  echo "slurm_sweep: SLURM_ARRAY_TASK_ID must be a positive integer, got '$task'" >&2; exit 2; }
[[ $per_task =~ $positive ]] || {
  echo "slurm_sweep: CASES_PER_TASK must be a positive integer, got '$per_task'" >&2; exit 2; }
cases=$(wc -l < "$jobs")
first=$(( (task - 1) * per_task + 1 ))
last=$(( task * per_task ))
if [ "$first" -gt "$cases" ]; then
  echo "slurm_sweep: task $task with $per_task cases per task starts at case $first, but" \
    "$jobs has $cases cases (submit --array=1-$(( (cases + per_task - 1) / per_task )))" >&2
  exit 2
fi
status=0
# Each line is a shell command: its words are the binary, "run", the case file, "-o", the output.
while IFS= read -r line; do
  eval "set -- $line"
  exe=$1 out=$5
  state=$("$exe" summary "$out" --format csv --columns status 2>/dev/null | tail -n 1)
  if [ "$state" = completed ] || [ "$state" = failed ]; then
    echo "slurm_sweep: task $task: $out is done ($state), skipped"
    continue
  fi
  echo "slurm_sweep: task $task: $line"
  eval "$line"
  rc=$?
  if [ $rc -ne 0 ]; then
    echo "slurm_sweep: task $task: exit status $rc" >&2
    status=$rc
  fi
done < <(sed -n "${first},${last}p" "$jobs")
exit $status
