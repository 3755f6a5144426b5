#!/usr/bin/env bash
# Reruns the simulation study of the paper's Section 5 on both scenario sets, scenarios/paper/
# (the nominal set: CG = CB, the literal reading of Table 1) and scenarios/paper_restoring/ (the
# restoring set: CB 6 cm above CG): every run, its six-panel figure (scripts/plot_run.py), one
# summary table of metrics per set (aiauv-sim summary) and the verdicts on the paper's eight
# claims (scripts/paper_claims.py).
#
#   scripts/reproduce_paper.sh               # both sets, fast variants (*_fast.yaml), ~20 s on 2 cores
#   scripts/reproduce_paper.sh --reference   # both sets, fixed-step RK4 at 1e-4 s as in the paper, ~7 min
#   scripts/reproduce_paper.sh --set paper_restoring   # one set
#   scripts/reproduce_paper.sh --only 'fig2*' --out /tmp/study
#
# Options:
#   --reference     the RK4 1e-4 s scenarios instead of the fast ones
#   --set NAME      only one set: paper (scenarios/paper/) or paper_restoring
#                   (scenarios/paper_restoring/); without it both sets run, in one pool of jobs
#   --out DIR       output folder; relative to the current directory. With --set: the set's
#                   runs go into DIR itself; without: into DIR/paper and DIR/paper_restoring.
#                   Default: results/NAME/fast for the fast variants, results/NAME for
#                   --reference, under the current directory (not the repository)
#   --jobs N        runs in parallel (default: the number of cores)
#   --only GLOB     only the scenarios whose name matches (e.g. 'fig[2-4]*')
#   --bin PATH      the aiauv-sim binary, relative to the current directory or a command name
#                   on PATH (default: build/aiauv-sim of this repository)
#   --no-plots      skip the figures
#   --no-replays    skip the HTML replays (aiauv-sim view, docs/replay.md)
#
# What it prints: a progress line per run; the total time; the paper's eight claims in one table
# with a column per set (claim | nominal set | restoring set), each cell the verdict (YES or NO,
# "not judged" when --only left out a run the claim needs) and the claim's key numbers; then
# where each set's runs (*.h5), figures (*.png), replays (*.html, one 3D replay beside each
# figure, opened offline in a browser), per-run summary (summary.md, summary.csv) and
# claims report with every table of scripts/paper_claims.py (claims.md) are. With --set, the
# set's summary table follows. On the nominal set three claims do not hold (SMC pitch offset,
# FL with allocation, FL on Table 3; docs/paper-reproduction.md), on the restoring set all eight
# do. The claims and the figures read the runs through the package aiauv built next to --bin
# (docs/python.md) and need numpy in /usr/bin/python3, the figures matplotlib as well (bash
# scripts/setup.sh installs them); without them they are skipped.
#
# Exit codes: 0 every run produced its file (and the figures, summaries and claims were written):
# a claim that does not hold, or a run that ends as `failed` (a controller that goes unstable,
# as feedback linearisation with allocation does on the nominal set), is a result, not an error;
# its file, figure and summary row are written like the others. 1 a run could not produce a file
# at all (bad input, output error: its log is printed) or a figure, a summary or the claims
# failed. 2 bad options, an unknown set, no scenario matching --only, or no simulator.
set -euo pipefail
export LC_ALL=C  # printf's %f and EPOCHREALTIME agree on the decimal point

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
caller=$PWD  # --out, --bin and the default results/ are relative to where the user stands

set_kind=fast
sets=(paper paper_restoring)
one_set=""
out=""
jobs=$(nproc 2>/dev/null || echo 2)
only="*"
bin="$root/build/aiauv-sim"
plots=1
replays=1
python=/usr/bin/python3  # Debian's, with numpy and matplotlib (scripts/setup.sh)

usage_error() { echo "reproduce_paper.sh: $*" >&2; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --reference) set_kind=reference ;;
    --set|--out|--jobs|--only|--bin)
      [ $# -ge 2 ] || usage_error "$1 needs a value (see --help)"
      case "$1" in
        --set) one_set=$2 ;;
        --out) out=$2 ;;
        --jobs) jobs=$2 ;;
        --only) only=$2 ;;
        --bin) bin=$2 ;;
      esac
      shift ;;
    --no-plots) plots=0 ;;
    --no-replays) replays=0 ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) usage_error "unknown option '$1' (see --help)" ;;
  esac
  shift
done

if [ -n "$one_set" ]; then
  case "$one_set" in
    paper|paper_restoring) sets=("$one_set") ;;
    *) usage_error "unknown set '$one_set' (paper or paper_restoring)" ;;
  esac
fi
[[ $jobs =~ ^[1-9][0-9]*$ ]] || usage_error "--jobs needs a positive whole number, not '$jobs'"
# A relative --bin is the caller's; a bare name is looked up on PATH.
case "$bin" in
  /*) ;;
  */*) bin="$caller/$bin" ;;
  *) bin=$(command -v "$bin" || echo "$bin") ;;
esac
[ -x "$bin" ] || usage_error "no simulator at $bin (build it first: cmake --build build -j2)"
case "$out" in
  "") ;;
  /*) ;;
  *) out="$caller/$out" ;;
esac

# The output folder of each set (index as in sets).
dirs=()
for s in "${sets[@]}"; do
  if [ -n "$out" ] && [ -n "$one_set" ]; then
    d=$out
  elif [ -n "$out" ]; then
    d=$out/$s
  else
    d=$caller/results/$s
    [ "$set_kind" = fast ] && d=$d/fast
  fi
  mkdir -p "$d/logs"
  d=$(cd "$d" && pwd)
  rm -f "$d/summary.md" "$d/summary.csv" "$d/claims.md"  # never show an earlier study's tables
  dirs+=("$d")
done
# A path as the user would type it: relative when it lies under the current directory.
shown() { case "$1" in "$caller"/*) echo "${1#"$caller"/}" ;; *) echo "$1" ;; esac; }
label_of() { case "$1" in paper) echo "nominal set" ;; paper_restoring) echo "restoring set" ;; esac; }

cd "$root"
# The scenarios of each set as "set index, scenario file" pairs.
pairs=()
count=0
for i in "${!sets[@]}"; do
  for f in scenarios/"${sets[$i]}"/*.yaml; do
    name=${f##*/} name=${name%.yaml}
    case "$name" in *_fast) is_fast=1 ;; *) is_fast=0 ;; esac
    if { [ "$set_kind" = fast ] && [ $is_fast = 1 ]; } || { [ "$set_kind" = reference ] && [ $is_fast = 0 ]; }; then
      # shellcheck disable=SC2053
      if [[ $name == $only ]]; then pairs+=("$i" "$f"); count=$((count + 1)); fi
    fi
  done
done
[ $count -gt 0 ] || usage_error "no scenario matches '$only'"

echo "paper study ($set_kind variants), ${sets[*]}: $count runs, $jobs at a time"
for i in "${!sets[@]}"; do echo "  ${sets[$i]} into $(shown "${dirs[$i]}")"; done
# Times in microseconds from bash's clock, without a process per reading.
start_us=${EPOCHREALTIME/./}

# One run: its output file, its log and its exit code in the set's folder.
run_one() {
  local f=$1 out=$2 set=$3 name t0_us rc
  name=${f##*/} name=${name%.yaml}
  t0_us=${EPOCHREALTIME/./}
  # No file of an earlier study may stand in for this run's (a run that exits 3 or 4 writes none).
  rm -f "$out/$name.h5" "$out/$name.png" "$out/$name.html"
  set +e
  "$AIAUV_STUDY_BIN" run "$f" -o "$out/$name.h5" -q > "$out/logs/$name.log" 2>&1
  rc=$?
  # The replay beside the figure, of every run that left a file (failed ones included).
  if [ "$AIAUV_STUDY_REPLAYS" = 1 ] && [ -f "$out/$name.h5" ]; then
    "$AIAUV_STUDY_BIN" view "$out/$name.h5" -o "$out/$name.html" -q >> "$out/logs/$name.log" 2>&1 \
      || echo "  note: $set/$name: no replay (see its log)"
  fi
  set -e
  echo "$rc" > "$out/logs/$name.rc"
  printf '  %-44s exit %d  %6.1f s wall\n' "$set/$name" "$rc" "$((${EPOCHREALTIME/./} - t0_us))e-6"
}
export -f run_one
export AIAUV_STUDY_BIN=$bin
export AIAUV_STUDY_REPLAYS=$replays
# paper_claims.py reads the runs with the package aiauv of the simulator's build tree
# (scripts/find_aiauv.py).
export AIAUV_SIM=$bin
# Longest first, so that no long run starts last: the fixed-step runs (RK4; the GSTA's
# sliding_mode in the fast set, 0.5 s each) before the CVODE ones (0.25-0.7 s), of both sets in
# one pool; the summaries keep the alphabetical order.
declare -A fixed_step=()  # the scenario files that name a fixed-step method, by one grep
scenario_files=()
for ((k = 1; k < ${#pairs[@]}; k += 2)); do scenario_files+=("${pairs[k]}"); done
while IFS= read -r f; do fixed_step[$f]=1; done \
  < <(grep -lE 'method: *(rk4|sliding_mode)' "${scenario_files[@]}" || true)
order=()
for pass in fixed other; do
  for ((k = 0; k < ${#pairs[@]}; k += 2)); do
    i=${pairs[k]} f=${pairs[k + 1]}
    if [ -n "${fixed_step[$f]:-}" ]; then is_fixed=1; else is_fixed=0; fi
    if { [ $pass = fixed ] && [ $is_fixed = 1 ]; } || { [ $pass = other ] && [ $is_fixed = 0 ]; }; then
      order+=("$f" "${dirs[$i]}" "${sets[$i]}")
    fi
  done
done
# Whether the claims and the figures can be made (numpy and the package aiauv), found out while
# the runs start.
"$python" -c "import sys; sys.path.insert(0, 'scripts'); import find_aiauv, numpy" 2>/dev/null &
check_pid=$!
printf '%s\n' "${order[@]}" | xargs -P "$jobs" -n 3 -d '\n' bash -c 'run_one "$@"' _ || true

status=0
all_files=()
set_files=()  # per set: its files, one line each
for i in "${!sets[@]}"; do
  files=""
  for ((k = 0; k < ${#pairs[@]}; k += 2)); do
    [ "${pairs[k]}" = "$i" ] || continue
    d=${dirs[$i]} name=${pairs[k + 1]##*/} name=${name%.yaml} rc=none
    if [ -r "$d/logs/$name.rc" ]; then read -r rc < "$d/logs/$name.rc" || true; fi
    # 0 completed, 1 failed (the controller went unstable), 130 interrupted: each leaves a file.
    if { [ "$rc" = 0 ] || [ "$rc" = 1 ] || [ "$rc" = 130 ]; } && [ -f "$d/$name.h5" ]; then
      all_files+=("$d/$name.h5")
      files+="$d/$name.h5"$'\n'
      [ "$rc" = 0 ] || echo "  note: ${sets[$i]}/$name ended with exit code $rc (see $(shown "$d/logs/$name.log"))"
    else
      echo "  error: ${sets[$i]}/$name produced no output (exit $rc):" >&2
      sed 's/^/    /' "$d/logs/$name.log" >&2
      status=1
    fi
  done
  set_files+=("$files")
done

# The claims and the figures read the runs through the package aiauv of the simulator's build
# tree.
have_claims=0
if wait "$check_pid"; then have_claims=1; fi
drew=0
if [ $plots = 1 ] && [ ${#all_files[@]} -gt 0 ]; then
  if [ $have_claims = 1 ] && "$python" -c 'import matplotlib' 2>/dev/null; then
    # One plotting process per job, each drawing its share (matplotlib's import costs about as
    # much as a figure).
    per_job=$(( (${#all_files[@]} + jobs - 1) / jobs ))
    printf '%s\n' "${all_files[@]}" | xargs -P "$jobs" -n "$per_job" -d '\n' \
      "$python" scripts/plot_run.py --each > /dev/null || status=1
    drew=1
  else
    echo "  figures skipped: $python lacks numpy or matplotlib, or no package aiauv next to $bin (bash scripts/setup.sh installs them; docs/python.md)" >&2
  fi
fi

# Per set the summary table (in the background, in parallel); the claims table of every set and
# each set's full claims report (claims.md) from one reading of the runs.
judged=()   # the folders with runs, for the claims table
labels=()
pids=()
for i in "${!sets[@]}"; do
  [ -n "${set_files[$i]}" ] || continue
  d=${dirs[$i]}
  mapfile -t files < <(printf '%s' "${set_files[$i]}")
  "$bin" summary "${files[@]}" --csv "$d/summary.csv" > "$d/summary.md" 2> "$d/logs/summary.err" &
  pids+=($!)
  if [ $have_claims = 1 ]; then
    judged+=("$d")
    labels+=(--label "$(label_of "${sets[$i]}")")
  fi
done
claims_table=""
if [ ${#judged[@]} -gt 0 ]; then
  claims_table=$("$python" scripts/paper_claims.py --table --reports "${judged[@]}" "${labels[@]}") \
    || status=1
elif [ ${#all_files[@]} -gt 0 ]; then
  echo "  claims skipped: $python lacks numpy, or no package aiauv next to $bin (bash scripts/setup.sh installs them; docs/python.md)" >&2
fi
for pid in "${pids[@]}"; do wait "$pid" || status=1; done
for d in "${dirs[@]}"; do
  for what in summary; do
    if [ -s "$d/logs/$what.err" ]; then sed 's/^/  /' "$d/logs/$what.err" >&2; fi
  done
done

echo
printf 'done in %.1f s (%d of %d runs wrote their file)\n' "$((${EPOCHREALTIME/./} - start_us))e-6" \
  "${#all_files[@]}" "$count"
if [ -n "$claims_table" ]; then
  echo
  echo "The paper's claims (scripts/paper_claims.py; criteria and every table in each set's claims.md):"
  echo
  echo "$claims_table"
fi
echo
echo "Per-run summaries (summary.md: markdown, summary.csv), claims reports, runs, figures and replays:"
for i in "${!sets[@]}"; do
  [ -n "${set_files[$i]}" ] || continue
  printf '  %-14s %s/  summary.md  summary.csv  claims.md  *.h5%s\n' "$(label_of "${sets[$i]}")" \
    "$(shown "${dirs[$i]}")" "$([ $drew = 1 ] && echo '  *.png')$([ $replays = 1 ] && echo '  *.html')"
done
if [ -n "$one_set" ] && [ -f "${dirs[0]}/summary.md" ]; then
  echo
  cat "${dirs[0]}/summary.md"
fi
exit $status
