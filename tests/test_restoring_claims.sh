#!/usr/bin/env bash
# The restoring set's "done" criterion as a regression test: the fast variants of
# scenarios/paper_restoring/ (scripts/reproduce_paper.sh --set paper_restoring) reproduce all
# eight claims of the paper's Section 5 (scripts/paper_claims.py --check); an unknown --set is a
# usage error (exit 2). The fast-vs-reference check needs the 25-minute reference set and is
# recorded in docs/paper-reproduction.md. Skipped (77) without h5py/numpy.
#
#   tests/test_restoring_claims.sh BIN PYTHON
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 BIN PYTHON" >&2; exit 2; }
bin=$1 python=$2
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$python" -c 'import h5py, numpy' 2>/dev/null || { echo "skipped: $python lacks h5py or numpy"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

rc=0
"$root/scripts/reproduce_paper.sh" --set no_such_set --out "$work/x" --bin "$bin" > /dev/null 2>&1 || rc=$?
[ $rc -eq 2 ] || fail "an unknown --set gave exit $rc, expected 2"

"$root/scripts/reproduce_paper.sh" --set paper_restoring --out "$work/study" --bin "$bin" --no-plots \
  > "$work/log" 2>&1 || fail "study exit $? (log: $(cat "$work/log"))"
[ "$(ls "$work/study"/*_fast.h5 | wc -l)" -eq 10 ] || fail "expected 10 fast runs"
"$python" "$root/scripts/paper_claims.py" "$work/study" --check > "$work/claims.md" \
  || fail "not every claim holds: $(sed -n '1,13p' "$work/claims.md")"
[ "$(grep -c '\*\*yes\*\*' "$work/claims.md")" -eq 8 ] || fail "expected 8 claims: $(sed -n '1,13p' "$work/claims.md")"
echo "restoring set: all 8 claims reproduced"
