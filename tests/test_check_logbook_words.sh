#!/usr/bin/env bash
# The work-log word check (tests/check_logbook_words.sh) can fail: on a copy of
# tests/logbook_words/fixture (read with find, not git) with notes.md planted in it at run time
# (the repository itself holds no such word), it reports exactly the planted line, by file and
# line, and exits 1; the near misses of clean.md and the binary data.bin are not reported; the
# fixture alone passes (exit 0); a second argument is a usage error (exit 2).
#
#   tests/test_check_logbook_words.sh
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
check=$here/check_logbook_words.sh
fixture=$here/logbook_words/fixture
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cp -r "$fixture" "$work/planted"
word="Ses""sion"  # assembled, so that this script holds no such word itself
planted="This table was measured in $word 3 on a quiet machine."
printf '# Notes\n\n%s\nNothing else here.\n' "$planted" > "$work/planted/notes.md"
rc=0
bash "$check" "$work/planted" > "$work/out" 2> "$work/err" || rc=$?
[ $rc -eq 1 ] || fail "the planted word gave exit $rc, expected 1 ($(cat "$work/out" "$work/err"))"
expected="notes.md:3:$planted"
[ "$(cat "$work/out")" = "$expected" ] || fail "reported: '$(cat "$work/out")', expected: '$expected'"
grep -q '1 line(s) with work-log words' "$work/err" || fail "no count on stderr: $(cat "$work/err")"

rc=0
bash "$check" "$fixture" > "$work/out" 2>&1 || rc=$?
[ $rc -eq 0 ] || fail "the fixture without the planted word gave exit $rc: $(cat "$work/out")"
[ ! -s "$work/out" ] || fail "output on a clean folder: $(cat "$work/out")"

rc=0
bash "$check" "$fixture" extra > /dev/null 2>&1 || rc=$?
[ $rc -eq 2 ] || fail "two arguments gave exit $rc, expected 2"
echo "check_logbook_words: the planted word is found, near misses and binary files are not"
