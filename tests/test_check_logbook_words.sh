#!/usr/bin/env bash
# The work-log word check (tests/check_logbook_words.sh) can fail: on tests/logbook_words/fixture
# (read with find, not git) it reports exactly the planted word of notes.md, by file and line,
# and exits 1; the near misses of clean.md and the binary data.bin are not reported; without
# notes.md the same folder passes (exit 0); a second argument is a usage error (exit 2).
#
#   tests/test_check_logbook_words.sh
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
check=$here/check_logbook_words.sh
fixture=$here/logbook_words/fixture
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

rc=0
bash "$check" "$fixture" > "$work/out" 2> "$work/err" || rc=$?
[ $rc -eq 1 ] || fail "the planted word gave exit $rc, expected 1 ($(cat "$work/out" "$work/err"))"
expected="notes.md:3:$(sed -n 3p "$fixture/notes.md")"  # the planted line, not repeated here
[ "$(cat "$work/out")" = "$expected" ] || fail "reported: '$(cat "$work/out")', expected: '$expected'"
grep -q '1 line(s) with work-log words' "$work/err" || fail "no count on stderr: $(cat "$work/err")"

cp -r "$fixture" "$work/clean"
rm "$work/clean/notes.md"
rc=0
bash "$check" "$work/clean" > "$work/out" 2>&1 || rc=$?
[ $rc -eq 0 ] || fail "the folder without the planted word gave exit $rc: $(cat "$work/out")"
[ ! -s "$work/out" ] || fail "output on a clean folder: $(cat "$work/out")"

rc=0
bash "$check" "$fixture" extra > /dev/null 2>&1 || rc=$?
[ $rc -eq 2 ] || fail "two arguments gave exit $rc, expected 2"
echo "check_logbook_words: the planted word is found, near misses and binary files are not"
