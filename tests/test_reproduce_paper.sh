#!/usr/bin/env bash
# The study script (scripts/reproduce_paper.sh) on the fast fig2_smc scenario of both sets: a run
# file, a figure, the summary table with its row and the CSV per set, the combined claims table
# with a column per set; --out, --bin and the default results/ are relative to the working
# directory of the caller, not of the repository; --set runs one set into --out itself. An
# unknown --only pattern and a simulator that cannot produce a file are errors (exit 2 and 1),
# and no table of an earlier study is left behind.
#
#   tests/test_reproduce_paper.sh BIN [PYTHON]
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: $0 BIN [PYTHON]" >&2; exit 2; }
bin=$1
python=${2:-/usr/bin/python3}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
script=$root/scripts/reproduce_paper.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# Both sets (the main job) from another directory, with a relative --out and a relative --bin.
mkdir -p "$work/elsewhere/tools"
ln -s "$bin" "$work/elsewhere/tools/aiauv-sim"
(cd "$work/elsewhere" && "$script" --only 'fig2_smc*' --out rel --bin tools/aiauv-sim) \
  > "$work/log" 2>&1 || fail "exit $? (log: $(cat "$work/log"))"
[ ! -e "$root/rel" ] || fail "a relative --out was resolved from the repository"
for s in paper paper_restoring; do
  d=$work/elsewhere/rel/$s
  [ -s "$d/fig2_smc_fast.h5" ] || fail "no run file in rel/$s (log: $(cat "$work/log"))"
  grep -q '"runs":\[{"name":"fig2_smc_fast"' "$d/fig2_smc_fast.html" \
    || fail "no replay beside the figure in rel/$s (log: $(cat "$work/log"))"
  grep -q '^| fig2_smc_fast | completed |' "$d/summary.md" \
    || fail "summary row missing in rel/$s: $(cat "$d/summary.md")"
  [ "$(wc -l < "$d/summary.csv")" -eq 2 ] || fail "rel/$s: the CSV should hold a header and one row"
  if "$python" -c 'import h5py, numpy, matplotlib' 2>/dev/null; then
    [ -s "$d/fig2_smc_fast.png" ] || fail "no figure in rel/$s"
    grep -q '^| SMC and GSTA fulfil' "$d/claims.md" || fail "no claims report in rel/$s"
  fi
done
grep -q '^done in [0-9.]* s' "$work/log" || fail "no total time: $(cat "$work/log")"
grep -q 'rel/paper/  summary.md' "$work/log" || fail "the summaries' place is not shown as given: $(cat "$work/log")"
if "$python" -c 'import h5py, numpy' 2>/dev/null; then
  # One table, a column per set; a claim whose runs --only left out is not judged.
  grep -q '^claim  *| nominal set  *| restoring set$' "$work/log" \
    || fail "no combined claims table with both columns: $(cat "$work/log")"
  grep -q '^1\. SMC and GSTA fulfil.*| NOT JUDGED: no run fig3_gsta *| NOT JUDGED: no run fig3_gsta' \
    "$work/log" || fail "claim 1 should be 'not judged' in both columns: $(cat "$work/log")"
fi

# One set from another directory: --out is the set's folder itself; without --out the runs go to
# results/paper/fast under the current directory.
mkdir -p "$work/cwd"
(cd "$work/cwd" && "$script" --set paper --only 'fig2_smc*' --bin "$bin" --no-plots) \
  > "$work/log" 2>&1 || fail "--set paper: exit $? (log: $(cat "$work/log"))"
[ -s "$work/cwd/results/paper/fast/fig2_smc_fast.h5" ] || fail "the default results/ is not under the caller's directory"
[ ! -e "$work/cwd/results/paper_restoring" ] || fail "--set paper ran the restoring set too"
grep -q '^| fig2_smc_fast | completed |' "$work/log" \
  || fail "--set prints the set's summary table: $(cat "$work/log")"
(cd "$work/cwd" && "$script" --set paper --only 'fig2_smc*' --out study --bin "$bin" --no-plots) \
  > "$work/log" 2>&1 || fail "--set paper --out: exit $? (log: $(cat "$work/log"))"
[ -s "$work/cwd/study/fig2_smc_fast.h5" ] || fail "--set with --out: the runs are not in --out itself"

rc=0
"$script" --only 'no_such_run' --out "$work/none" --bin "$bin" > /dev/null 2>&1 || rc=$?
[ $rc -eq 2 ] || fail "an unmatched --only gave exit $rc, expected 2"
rc=0
"$script" --out > /dev/null 2>&1 || rc=$?
[ $rc -eq 2 ] || fail "--out without a value gave exit $rc, expected 2"

# A simulator that rejects its input writes no file: exit 1, and the earlier tables are gone.
printf '#!/bin/sh\n[ "$1" = run ] && { echo "error: rejected" >&2; exit 3; }\nexit 0\n' > "$work/bad"
chmod +x "$work/bad"
rc=0
"$script" --set paper --only 'fig2_smc*' --out "$work/cwd/study" --bin "$work/bad" --no-plots \
  > "$work/log2" 2>&1 || rc=$?
[ $rc -eq 1 ] || fail "a run without output gave exit $rc, expected 1"
[ ! -e "$work/cwd/study/fig2_smc_fast.h5" ] || fail "the earlier run file was left standing in"
[ ! -e "$work/cwd/study/summary.md" ] || fail "the earlier summary was left behind"
grep -q "produced no output" "$work/log2" || fail "no error message: $(cat "$work/log2")"
echo PASS
