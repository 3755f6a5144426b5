#!/usr/bin/env bash
# Regenerates the regression references tests/data/SET_short/*.h5 after a deliberate change of
# results, and says what changed: each new run is compared with the reference it replaces
# (within the regression tests' tolerances: rtol = atol = 1e-9 for the paper sets,
# tests/paper_regression.sh; 1e-6 for vms, tests/vms_regression.sh) before it is written. SET = paper and
# paper_restoring: the short runs of scripts/paper_short_run.sh for every RK4 scenario of
# scenarios/SET/ (not the *_fast variants); SET = vms: the runs of scripts/vms_short_run.sh for
# every scenario of scenarios/vms/.
#
#   scripts/update_references.sh [--bin build/aiauv-sim] [--dry-run] [--set SET] [NAME ...]
#
# --dry-run reports the differences without replacing anything; --set limits it to one set
# (NAMEs then name scenarios of that set). Commit the new files with a note of why the results
# changed.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin="$root/build/aiauv-sim"
dry=0
sets=(paper paper_restoring vms)
names=()
while [ $# -gt 0 ]; do
  case "$1" in
    --bin) bin=$2; shift ;;
    --dry-run) dry=1 ;;
    --set) sets=("$2"); shift ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "update_references.sh: unknown option '$1'" >&2; exit 2 ;;
    *) names+=("$1") ;;
  esac
  shift
done
[ -x "$bin" ] || { echo "update_references.sh: no simulator at $bin" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
changed=0 added=0 same=0
for set in "${sets[@]}"; do
  [ -d "$root/scenarios/$set" ] || { echo "update_references.sh: no scenario set '$set'" >&2; exit 2; }
  runner="$root/scripts/paper_short_run.sh"
  tol=1e-9
  if [ "$set" = vms ]; then runner="$root/scripts/vms_short_run.sh"; tol=1e-6; fi
  set_names=("${names[@]}")
  if [ ${#set_names[@]} -eq 0 ]; then
    for f in "$root"/scenarios/"$set"/*.yaml; do
      n=$(basename "$f" .yaml)
      case "$set/$n" in vms/*) set_names+=("$n") ;; *_fast) ;; *) set_names+=("$n") ;; esac
    done
  fi
  data="$root/tests/data/${set}_short"
  mkdir -p "$data" "$work/$set"
  for n in "${set_names[@]}"; do
    out="$work/$set/$n.h5"
    "$runner" "$bin" "$root/scenarios/$set/$n.yaml" "$out"
    if [ ! -f "$data/$n.h5" ]; then
      echo "new       $set/$n"
      added=$((added + 1))
    else
      rc=0
      "$bin" compare "$out" "$data/$n.h5" --rtol "$tol" --atol "$tol" -q > "$work/$set/$n.txt" 2>&1 || rc=$?
      if [ $rc = 0 ]; then
        echo "unchanged $set/$n"
        same=$((same + 1))
        continue  # keep the old file: no churn in git for identical results
      elif [ $rc = 1 ]; then
        echo "CHANGED   $set/$n:"
        sed 's/^/    /' "$work/$set/$n.txt"
        changed=$((changed + 1))
      else
        echo "update_references: cannot compare $set/$n (exit $rc):" >&2
        cat "$work/$set/$n.txt" >&2
        exit 1
      fi
    fi
    [ $dry = 1 ] || cp "$out" "$data/$n.h5"
  done
done
echo "update_references: $changed changed, $added new, $same unchanged$([ $dry = 1 ] && echo ' (dry run: nothing written)')"
