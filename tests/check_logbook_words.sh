#!/usr/bin/env bash
# The tree speaks of itself: docs, comments and tests say what the software is and does, not in
# which round of work or by whom it was done (that history is git log). This check fails on the
# words of a work log in any text file.
#
#   tests/check_logbook_words.sh [DIR]
#
# DIR (default: the repository holding this script) is read as its git-tracked files when it is
# the top of a git work tree, otherwise as every file under it (find; .git, and build* and
# results at DIR's top, are skipped there, as .gitignore skips them). Binary files are skipped.
# Prints FILE:LINE: TEXT for every hit and exits 1 if there is one, 0 if there is none, 2 on a
# usage error.
#
# Each pattern is an extended regular expression matched case-insensitively, and each starts
# with \b: written out in this file, the 'b' of that \b precedes the word, so no pattern matches
# its own text and the script can scan itself.
set -uo pipefail

PATTERNS=(
  '\bsessions?\b'
  '\bhelpers?\b'
  '\bthe lead\b'
  "\blead's\b"
  '\bengineers?\b'
  '\b(second|third|fourth|fifth) pass\b'
  '\bpass [0-9]+\b'
  '\brounds? [0-9]+\b'
)

if [[ $# -gt 1 ]]; then
  echo "usage: $0 [DIR]" >&2
  exit 2
fi
root=${1:-"$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"}
if [[ ! -d $root ]]; then
  echo "$0: not a directory: $root" >&2
  exit 2
fi
root=$(cd "$root" && pwd -P)

list_files() {
  local top
  top=$(git -C "$root" rev-parse --show-toplevel 2>/dev/null) || top=
  if [[ -n $top && $(cd "$top" && pwd -P) == "$root" ]]; then
    git -C "$root" ls-files -z
  else
    (cd "$root" && find . \( -name .git -o -path './build*' -o -path ./results \) -prune \
      -o -type f -print0 | sed -z 's#^\./##')
  fi
}

grep_args=(-n -I -i -E -H)
for p in "${PATTERNS[@]}"; do grep_args+=(-e "$p"); done

hits=0
errors=0
while IFS= read -r -d '' file; do
  [[ -f $root/$file ]] || continue  # tracked but deleted in the work tree
  # -I skips binary files; -H names the file even when it is the only one.
  out=$(cd "$root" && grep "${grep_args[@]}" -- "$file")
  case $? in
    0)
      printf '%s\n' "$out"
      hits=$((hits + $(printf '%s\n' "$out" | wc -l)))
      ;;
    1) ;;
    *) errors=$((errors + 1)) ;;
  esac
done < <(list_files)

if [[ $errors -gt 0 ]]; then
  echo "$0: $errors file(s) under $root could not be read" >&2
  exit 2
fi
if [[ $hits -gt 0 ]]; then
  echo "$hits line(s) with work-log words under $root: say what the code is or does instead" >&2
  exit 1
fi
exit 0
