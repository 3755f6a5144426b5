#!/usr/bin/env bash
# The paper's claims both ways, on one run of the main job (scripts/reproduce_paper.sh without
# --set: the fast variants of scenarios/paper/ and scenarios/paper_restoring/, no figures):
# scripts/paper_claims.py --check exits 0 on the restoring set (all eight claims hold) and 1 on
# the nominal set (claims 2, 5 and 8 do not, each named on stderr); the main job itself exits 0
# (a claim that does not hold is a result) and prints the combined table with its count per set.
# Usage errors: an unknown --set (exit 2), a folder without study runs (exit 2). The
# fast-vs-reference check needs the 25-minute reference set and is recorded in
# docs/paper-reproduction.md. Skipped (77) without h5py/numpy or the package aiauv.
#
#   tests/test_restoring_claims.sh BIN PYTHON
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 BIN PYTHON" >&2; exit 2; }
bin=$1 python=$2
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
claims=$root/scripts/paper_claims.py
"$python" -c 'import h5py, numpy' 2>/dev/null || { echo "skipped: $python lacks h5py or numpy"; exit 77; }
# paper_claims.py reads through the package aiauv next to the simulator (docs/python.md).
export AIAUV_SIM=$bin
"$python" -c "import sys; sys.path.insert(0, '$root/scripts'); import find_aiauv" 2>/dev/null \
  || { echo "skipped: no Python package aiauv for $bin (docs/python.md)"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

rc=0
"$root/scripts/reproduce_paper.sh" --set no_such_set --out "$work/x" --bin "$bin" > /dev/null 2>&1 || rc=$?
[ $rc -eq 2 ] || fail "an unknown --set gave exit $rc, expected 2"
mkdir -p "$work/empty"
rc=0
"$python" "$claims" "$work/empty" --check > /dev/null 2>&1 || rc=$?
[ $rc -eq 2 ] || fail "a folder without runs gave exit $rc, expected 2"

"$root/scripts/reproduce_paper.sh" --out "$work/study" --bin "$bin" --no-plots \
  > "$work/log" 2>&1 || fail "main job exit $? (log: $(cat "$work/log"))"
nominal=$work/study/paper restoring=$work/study/paper_restoring
[ "$(ls "$nominal"/*_fast.h5 | wc -l)" -eq 10 ] || fail "expected 10 fast runs of the nominal set"
[ "$(ls "$restoring"/*_fast.h5 | wc -l)" -eq 10 ] || fail "expected 10 fast runs of the restoring set"
grep -q '^nominal set: 5 of 8 hold; restoring set: 8 of 8 hold$' "$work/log" \
  || fail "the main job's claims table: $(cat "$work/log")"

"$python" "$claims" "$restoring" --check > "$work/claims.md" 2> "$work/claims.err" \
  || fail "restoring set: not every claim holds: $(sed -n '1,13p' "$work/claims.md") $(cat "$work/claims.err")"
[ "$(grep -c '\*\*yes\*\*' "$work/claims.md")" -eq 8 ] || fail "expected 8 claims: $(sed -n '1,13p' "$work/claims.md")"
[ ! -s "$work/claims.err" ] || fail "restoring set: --check complained: $(cat "$work/claims.err")"

rc=0
"$python" "$claims" "$nominal" --check > "$work/nominal.md" 2> "$work/nominal.err" || rc=$?
[ $rc -eq 1 ] || fail "nominal set: --check gave exit $rc, expected 1"
[ "$(grep -c '\*\*yes\*\*' "$work/nominal.md")" -eq 5 ] || fail "nominal set: expected 5 claims: $(sed -n '1,13p' "$work/nominal.md")"
[ "$(grep -c '^paper_claims.py: ' "$work/nominal.err")" -eq 3 ] || fail "nominal set: expected 3 claims named: $(cat "$work/nominal.err")"
for n in 2 5 8; do
  grep -q "^paper_claims.py: .*: claim $n no: " "$work/nominal.err" || fail "nominal set: claim $n not named: $(cat "$work/nominal.err")"
done

# The main job's claims.md per set (written by --reports from its one reading of both sets) is
# the one-folder output.
"$python" "$claims" "$restoring" > "$work/restoring_alone.md" || fail "restoring set alone"
cmp -s "$restoring/claims.md" "$work/restoring_alone.md" || fail "restoring/claims.md is not the one-folder output"
cmp -s "$nominal/claims.md" "$work/nominal.md" || fail "paper/claims.md is not the one-folder output"

# Both folders at once: --check fails while one of them fails.
rc=0
"$python" "$claims" "$nominal" "$restoring" --check > /dev/null 2>&1 || rc=$?
[ $rc -eq 1 ] || fail "both sets: --check gave exit $rc, expected 1"
echo "restoring set: all 8 claims hold (--check exit 0); nominal set: 5 of 8 (--check exit 1)"
