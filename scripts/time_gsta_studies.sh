#!/usr/bin/env bash
# What the GSTA costs in the studies (docs/performance.md, "The GSTA in fast mode"): in one run,
# (a) the fast paper study of both sets (scripts/reproduce_paper.sh --no-plots --no-replays) and
# (b) the robustness study (scenarios/studies/robustness.yaml) as shipped, its GSTA cases on
# sliding_mode, and as a variant with the GSTA cases on RK4 at 5e-4 s (their setting before
# sliding_mode; the variant study is written into the work directory). For each: the CPU seconds
# summed over its runs (each run file's cpu_time_s), those of its GSTA runs, and the wall time;
# then the ratios RK4 variant / shipped.
#
#   scripts/time_gsta_studies.sh                       # everything: the 400 cases twice, --jobs 2
#   scripts/time_gsta_studies.sh --samples 2 --no-fast-study   # 8 + 8 cases, a quick check
#
# Options:
#   --jobs N          worker processes of each study (default 2)
#   --samples N       the robustness study's random draws per controller (default: the study's,
#                     100: 400 cases)
#   --step S          the RK4 step of the variant's GSTA cases [s] (default 5e-4)
#   --no-fast-study   skip (a)
#   --keep DIR        work in DIR (created; must be empty or absent) and keep it; default a
#                     temporary directory, removed at the end
#   --bin PATH        the aiauv-sim binary (default: AIAUV_SIM, else build/aiauv-sim)
#
# Needs /usr/bin/python3 with h5py and yaml (scripts/setup.sh). Exit codes: 0 every study ran
# (a run that ends as failed is a result), 1 a study or its timing failed (its log is printed),
# 2 bad options or no simulator.
set -euo pipefail
export LC_ALL=C

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin=${AIAUV_SIM:-$root/build/aiauv-sim}
jobs=2
samples=""
step=5e-4
fast=1
keep=""
python=/usr/bin/python3

usage_error() { echo "time_gsta_studies.sh: $*" >&2; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --jobs|--samples|--step|--keep|--bin)
      [ $# -ge 2 ] || usage_error "$1 needs a value (see --help)"
      case "$1" in
        --jobs) jobs=$2 ;;
        --samples) samples=$2 ;;
        --step) step=$2 ;;
        --keep) keep=$2 ;;
        --bin) bin=$2 ;;
      esac
      shift ;;
    --no-fast-study) fast=0 ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) usage_error "unknown option '$1' (see --help)" ;;
  esac
  shift
done
[[ $jobs =~ ^[1-9][0-9]*$ ]] || usage_error "--jobs needs a positive integer, got '$jobs'"
[ -z "$samples" ] || [[ $samples =~ ^[1-9][0-9]*$ ]] ||
  usage_error "--samples needs a positive integer, got '$samples'"
[[ $step =~ ^[0-9.]+([eE][-+]?[0-9]+)?$ ]] || usage_error "--step needs a number, got '$step'"
[ -x "$bin" ] || usage_error "no aiauv-sim at $bin (build first, or --bin)"
bin=$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")

if [ -n "$keep" ]; then
  [ ! -e "$keep" ] || [ -z "$(ls -A "$keep")" ] || usage_error "--keep $keep is not empty"
  mkdir -p "$keep"
  work=$(cd "$keep" && pwd)
else
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
fi

# The wall time of a command in seconds; its output goes to LOG, which is printed if it fails.
timed() {
  local log=$1 start end
  shift
  start=$(date +%s.%N)
  if ! "$@" > "$log" 2>&1; then
    echo "time_gsta_studies.sh: failed: $*" >&2
    cat "$log" >&2
    exit 1
  fi
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.2f", b - a }'
}

study=$root/scenarios/studies/robustness.yaml
variant=$work/robustness_gsta_rk4.yaml
# The variant: the shipped study with the GSTA's integrator of the controller/integrator zip
# replaced, and the base scenario and file values made absolute (the variant lives elsewhere).
"$python" - "$study" "$variant" "$root" "$step" <<'EOF' || exit 1
import os, sys, yaml
src, dst, root, step = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
here = os.path.dirname(os.path.abspath(src))
s = yaml.safe_load(open(src))
s["name"] = "robustness_gsta_rk4"
s["scenario"] = os.path.normpath(os.path.join(here, s["scenario"]))

def absolute(v):
    for d in (here, os.path.join(root, "configs")):
        if isinstance(v, str) and os.path.exists(os.path.join(d, v)):
            return os.path.join(d, v)
    return v

changed = 0
for axis in s["axes"]:
    members = axis.get("zip", [axis])
    for m in members:
        if m.get("key") in ("controller", "robot", "controller_robot", "kinematic_control") \
                and "values" in m:
            m["values"] = [absolute(v) for v in m["values"]]
    keys = [m.get("key") for m in members]
    if "controller" in keys and "integrator" in keys:
        controllers = members[keys.index("controller")]["values"]
        integrators = members[keys.index("integrator")]["values"]
        for i, c in enumerate(controllers):
            if isinstance(c, str) and "gsta" in os.path.basename(c):
                integrators[i] = {"method": "rk4", "step_s": step}
                changed += 1
if changed == 0:
    sys.exit(f"time_gsta_studies.sh: {src}: no GSTA controller beside an integrator in a zip "
             "group: the variant cannot be written")
with open(dst, "w") as f:
    f.write(f"# {src} with the GSTA cases on RK4 at {step:g} s (scripts/time_gsta_studies.sh)\n")
    yaml.safe_dump(s, f, sort_keys=False, default_flow_style=None)
EOF

sample_args=()
[ -z "$samples" ] || sample_args=(--samples "$samples")

echo "# $(date -u +%FT%TZ), $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)," \
  "$("$bin" --version)"
fast_wall=-
if [ "$fast" = 1 ]; then
  fast_wall=$(timed "$work/fast.log" "$root/scripts/reproduce_paper.sh" --no-plots --no-replays \
    --jobs "$jobs" --bin "$bin" --out "$work/fast")
fi
shipped_wall=$(timed "$work/shipped.log" "$bin" sweep "$study" -o "$work/shipped" \
  --jobs "$jobs" "${sample_args[@]}")
variant_wall=$(timed "$work/variant.log" "$bin" sweep "$variant" -o "$work/variant" \
  --jobs "$jobs" "${sample_args[@]}")

# CPU seconds from the run files; the GSTA runs by the law recorded in each file. The variant's
# GSTA cases are checked to have run RK4 at the step, the shipped ones sliding_mode.
"$python" - "$work" "$fast" "$fast_wall" "$shipped_wall" "$variant_wall" "$step" <<'EOF'
import glob, os, sys
import h5py

work, fast, walls, step = sys.argv[1], sys.argv[2] == "1", sys.argv[3:6], float(sys.argv[6])


def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def runs(pattern, gsta_method=None):
    """(count, CPU s, GSTA count, GSTA CPU s, statuses) over the run files."""
    n = cpu = ng = cpug = 0
    statuses = {}
    files = sorted(glob.glob(pattern))
    if not files:
        sys.exit(f"time_gsta_studies.sh: no run files {pattern}")
    for path in files:
        with h5py.File(path, "r") as f:
            a = f.attrs
            c = float(a["cpu_time_s"])
            st = text(a["status"])
            statuses[st] = statuses.get(st, 0) + 1
            n += 1
            cpu += c
            if text(a["controller"]) == "gsta":
                ng += 1
                cpug += c
                method = text(a["integrator"])
                if gsta_method and (method != gsta_method[0] or
                                    (gsta_method[1] and abs(float(a["integrator_step_s"]) -
                                                            gsta_method[1]) > 1e-12)):
                    sys.exit(f"time_gsta_studies.sh: {path}: the GSTA ran {method} at "
                             f"{float(a['integrator_step_s']):g} s, not {gsta_method[0]}")
    return n, cpu, ng, cpug, statuses


rows = []
if fast:
    rows.append(("fast study (both sets)", runs(os.path.join(work, "fast", "*", "*.h5")), walls[0]))
shipped = runs(os.path.join(work, "shipped", "runs", "case_*.h5"), ("sliding_mode", None))
variant = runs(os.path.join(work, "variant", "runs", "case_*.h5"), ("rk4", step))
rows.append(("robustness, GSTA on sliding_mode (shipped)", shipped, walls[1]))
rows.append((f"robustness, GSTA on RK4 {step:g} s", variant, walls[2]))
print("| study | runs | CPU s (sum of cpu_time_s) | GSTA runs | their CPU s | wall s | statuses |")
print("|---|---:|---:|---:|---:|---:|---|")
for label, (n, cpu, ng, cpug, st), wall in rows:
    print(f"| {label} | {n} | {cpu:.2f} | {ng} | {cpug:.2f} | {wall} | "
          + ", ".join(f"{k} {v}" for k, v in sorted(st.items())) + " |")
cpu_ratio = variant[1] / shipped[1]
gsta_ratio = variant[3] / shipped[3] if shipped[3] > 0 else float("nan")
wall_ratio = float(walls[2]) / float(walls[1])
print(f"\nrobustness, RK4 variant / shipped: CPU {cpu_ratio:.2f}x, the GSTA runs' CPU "
      f"{gsta_ratio:.2f}x, wall {wall_ratio:.2f}x")
EOF
