#!/usr/bin/env bash
# Regenerates the regression references tests/data/paper_short/*.h5 (the short runs of
# scripts/paper_short_run.sh for every RK4 scenario of scenarios/paper/) after a deliberate
# change of results, and says what changed: each new run is compared with the reference it
# replaces (rtol 1e-6 / atol 1e-6, as the regression test) before it is written.
#
#   scripts/update_references.sh [--bin build/aiauv-sim] [--dry-run] [NAME ...]
#
# --dry-run reports the differences without replacing anything. Commit the new files with a
# note of why the results changed.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin="$root/build/aiauv-sim"
dry=0
names=()
while [ $# -gt 0 ]; do
  case "$1" in
    --bin) bin=$2; shift ;;
    --dry-run) dry=1 ;;
    -h|--help) sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "update_references.sh: unknown option '$1'" >&2; exit 2 ;;
    *) names+=("$1") ;;
  esac
  shift
done
[ -x "$bin" ] || { echo "update_references.sh: no simulator at $bin" >&2; exit 2; }
if [ ${#names[@]} -eq 0 ]; then
  for f in "$root"/scenarios/paper/*.yaml; do
    n=$(basename "$f" .yaml)
    case "$n" in *_fast) ;; *) names+=("$n") ;; esac
  done
fi
data="$root/tests/data/paper_short"
mkdir -p "$data"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
changed=0 added=0 same=0
for n in "${names[@]}"; do
  "$root/scripts/paper_short_run.sh" "$bin" "$root/scenarios/paper/$n.yaml" "$work/$n.h5"
  if [ ! -f "$data/$n.h5" ]; then
    echo "new       $n"
    added=$((added + 1))
  else
    rc=0
    "$bin" compare "$work/$n.h5" "$data/$n.h5" --rtol 1e-6 --atol 1e-6 -q > "$work/$n.txt" 2>&1 || rc=$?
    if [ $rc = 0 ]; then
      echo "unchanged $n"
      same=$((same + 1))
      continue  # keep the old file: no churn in git for identical results
    elif [ $rc = 1 ]; then
      echo "CHANGED   $n:"
      sed 's/^/    /' "$work/$n.txt"
      changed=$((changed + 1))
    else
      echo "update_references: cannot compare $n (exit $rc):" >&2
      cat "$work/$n.txt" >&2
      exit 1
    fi
  fi
  [ $dry = 1 ] || cp "$work/$n.h5" "$data/$n.h5"
done
echo "update_references: $changed changed, $added new, $same unchanged$([ $dry = 1 ] && echo ' (dry run: nothing written)')"
