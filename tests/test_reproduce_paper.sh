#!/usr/bin/env bash
# The study script (scripts/reproduce_paper.sh) on one fast scenario: a run file, the summary
# table with its row, the CSV; an unknown --only pattern and a simulator that cannot produce a
# file are errors (exit 2 and 1), and no table of an earlier study is left behind.
#
#   tests/test_reproduce_paper.sh BIN
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: $0 BIN" >&2; exit 2; }
bin=$1
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$root/scripts/reproduce_paper.sh" --only 'fig2_smc*' --out "$work/study" --bin "$bin" --no-plots \
  > "$work/log" 2>&1 || fail "exit $? (log: $(cat "$work/log"))"
[ -s "$work/study/fig2_smc_fast.h5" ] || fail "no run file"
grep -q '^| fig2_smc_fast | completed |' "$work/study/summary.md" \
  || fail "summary row missing: $(cat "$work/study/summary.md")"
[ "$(wc -l < "$work/study/summary.csv")" -eq 2 ] || fail "CSV should hold a header and one row"

rc=0
"$root/scripts/reproduce_paper.sh" --only 'no_such_run' --out "$work/none" --bin "$bin" > /dev/null 2>&1 || rc=$?
[ $rc -eq 2 ] || fail "an unmatched --only gave exit $rc, expected 2"

# A simulator that rejects its input writes no file: exit 1, and the earlier table is gone.
printf '#!/bin/sh\n[ "$1" = run ] && { echo "error: rejected" >&2; exit 3; }\nexit 0\n' > "$work/bad"
chmod +x "$work/bad"
rc=0
"$root/scripts/reproduce_paper.sh" --only 'fig2_smc*' --out "$work/study" --bin "$work/bad" --no-plots \
  > "$work/log2" 2>&1 || rc=$?
[ $rc -eq 1 ] || fail "a run without output gave exit $rc, expected 1"
[ ! -e "$work/study/fig2_smc_fast.h5" ] || fail "the earlier run file was left standing in"
[ ! -e "$work/study/summary.md" ] || fail "the earlier summary was left behind"
grep -q "produced no output" "$work/log2" || fail "no error message: $(cat "$work/log2")"
echo PASS
