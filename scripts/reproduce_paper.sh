#!/usr/bin/env bash
# Reruns the simulation study of the paper's Section 5 (scenarios/paper/): every run, its
# six-panel figure (scripts/plot_run.py) and one summary table of metrics for all runs
# (aiauv-sim summary), into one folder.
#
#   scripts/reproduce_paper.sh               # the fast variants (*_fast.yaml), ~10 s on 2 cores
#   scripts/reproduce_paper.sh --reference   # fixed-step RK4 at 1e-4 s as in the paper, ~4 min on 2 cores
#   scripts/reproduce_paper.sh --set paper_restoring   # the same study, CB above CG
#   scripts/reproduce_paper.sh --only 'fig2*' --out /tmp/study
#
# Options:
#   --reference     the RK4 1e-4 s scenarios instead of the fast ones
#   --set NAME      the scenario set: paper (default, scenarios/paper/: CG = CB, the literal
#                   reading) or paper_restoring (scenarios/paper_restoring/: CB above CG)
#   --out DIR       output folder (default results/NAME; the fast set goes to DIR/fast)
#   --jobs N        runs in parallel (default: the number of cores)
#   --only GLOB     only the scenarios whose name matches (e.g. 'fig[2-4]*')
#   --bin PATH      the aiauv-sim binary (default build/aiauv-sim)
#   --no-plots      skip the figures (no Python needed)
#
# A run that ends as `failed` (a controller that goes unstable, which the paper reports for
# feedback linearisation at k_p = 10 on the Table 3 plant) is a result, not an error: its file,
# figure and summary row are written like the others. The script exits 1 only when a run could
# not produce a file at all (bad input, output error) or a figure or the summary failed.
set -euo pipefail
export LC_ALL=C  # printf's %f and awk's numbers agree on the decimal point

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

set_kind=fast
set_name=paper
out=""
jobs=$(nproc 2>/dev/null || echo 2)
only="*"
bin="$root/build/aiauv-sim"
plots=1
python=/usr/bin/python3  # Debian's, with h5py, numpy and matplotlib (scripts/setup.sh)

while [ $# -gt 0 ]; do
  case "$1" in
    --reference) set_kind=reference ;;
    --set) set_name=$2; shift ;;
    --out) out=$2; shift ;;
    --jobs) jobs=$2; shift ;;
    --only) only=$2; shift ;;
    --bin) bin=$2; shift ;;
    --no-plots) plots=0 ;;
    -h|--help) sed -n '2,25p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "reproduce_paper.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done

case "$set_name" in
  paper|paper_restoring) ;;
  *) echo "reproduce_paper.sh: unknown set '$set_name' (paper or paper_restoring)" >&2; exit 2 ;;
esac
[ -x "$bin" ] || { echo "reproduce_paper.sh: no simulator at $bin (build it first: cmake --build build -j2)" >&2; exit 2; }
if [ -z "$out" ]; then
  out=results/$set_name
  [ "$set_kind" = fast ] && out=results/$set_name/fast
fi
mkdir -p "$out"
out=$(cd "$out" && pwd)
rm -f "$out/summary.md" "$out/summary.csv"  # never show an earlier study's table

scenarios=()
for f in scenarios/"$set_name"/*.yaml; do
  name=$(basename "$f" .yaml)
  case "$name" in *_fast) is_fast=1 ;; *) is_fast=0 ;; esac
  if { [ "$set_kind" = fast ] && [ $is_fast = 1 ]; } || { [ "$set_kind" = reference ] && [ $is_fast = 0 ]; }; then
    # shellcheck disable=SC2053
    [[ $name == $only ]] && scenarios+=("$f")
  fi
done
[ ${#scenarios[@]} -gt 0 ] || { echo "reproduce_paper.sh: no scenario matches '$only'" >&2; exit 2; }

echo "$set_name study ($set_kind set): ${#scenarios[@]} runs, $jobs at a time, into $out"
start=$(date +%s)

# One run: its output file, its log, its exit code in $out/logs.
mkdir -p "$out/logs"
run_one() {
  local f=$1 bin=$2 out=$3 name
  name=$(basename "$f" .yaml)
  local t0 rc
  t0=$(date +%s.%N)
  # No file of an earlier study may stand in for this run's (a run that exits 3 or 4 writes none).
  rm -f "$out/$name.h5" "$out/$name.png"
  set +e
  "$bin" run "$f" -o "$out/$name.h5" -q > "$out/logs/$name.log" 2>&1
  rc=$?
  set -e
  echo "$rc" > "$out/logs/$name.rc"
  printf '  %-28s exit %d  %6.1f s wall\n' "$name" "$rc" "$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')"
}
export -f run_one
# Longest first, so that no long run starts last: the fixed-step RK4 runs (the GSTA's in the
# fast set) before the CVODE ones; the summary keeps the alphabetical order.
run_order=()
for f in "${scenarios[@]}"; do grep -q 'method: *rk4' "$f" && run_order+=("$f"); done
for f in "${scenarios[@]}"; do grep -q 'method: *rk4' "$f" || run_order+=("$f"); done
printf '%s\n' "${run_order[@]}" | xargs -P "$jobs" -I{} bash -c 'run_one "$@"' _ {} "$bin" "$out" || true

status=0
files=()
for f in "${scenarios[@]}"; do
  name=$(basename "$f" .yaml)
  rc=$(cat "$out/logs/$name.rc" 2>/dev/null || echo none)
  # 0 completed, 1 failed (the controller went unstable), 130 interrupted: each leaves a file.
  if { [ "$rc" = 0 ] || [ "$rc" = 1 ] || [ "$rc" = 130 ]; } && [ -f "$out/$name.h5" ]; then
    files+=("$out/$name.h5")
    [ "$rc" = 0 ] || echo "  note: $name ended with exit code $rc (see $out/logs/$name.log)"
  else
    echo "  error: $name produced no output (exit $rc):" >&2
    sed 's/^/    /' "$out/logs/$name.log" >&2
    status=1
  fi
done

if [ $plots = 1 ] && [ ${#files[@]} -gt 0 ]; then
  if "$python" -c 'import h5py, numpy, matplotlib' 2>/dev/null; then
    # One plotting process per job, each drawing its share (matplotlib's import costs about as
    # much as a figure).
    per_job=$(( (${#files[@]} + jobs - 1) / jobs ))
    printf '%s\n' "${files[@]}" | xargs -P "$jobs" -n "$per_job" -d '\n' \
      "$python" scripts/plot_run.py --each > /dev/null || status=1
  else
    echo "  figures skipped: $python lacks h5py, numpy or matplotlib (bash scripts/setup.sh installs them)" >&2
  fi
fi

if [ ${#files[@]} -gt 0 ]; then
  "$bin" summary "${files[@]}" --csv "$out/summary.csv" > "$out/summary.md" || status=1
fi

echo
echo "done in $(( $(date +%s) - start )) s:"
echo "  runs     $out/*.h5"
[ $plots = 1 ] && echo "  figures  $out/*.png"
echo "  summary  $out/summary.md  (markdown)  and  $out/summary.csv"
[ -f "$out/summary.md" ] && { echo; cat "$out/summary.md"; }
exit $status
