#!/usr/bin/env bash
# Seed corpora of the libFuzzer targets (docs/fuzzing.md) from the repository's configs and
# scenarios, one directory per target under OUT_DIR:
#   tests/fuzz/make_corpus.sh OUT_DIR [AIAUV_SIM]
# AIAUV_SIM (default build/aiauv-sim) writes a small run file for fuzz_hdf5.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
out=${1:?usage: make_corpus.sh OUT_DIR [AIAUV_SIM]}
sim=${2:-$root/build/aiauv-sim}
mkdir -p "$out"/robot "$out"/scenario "$out"/set "$out"/hdf5

cp "$root"/configs/robots/*.yaml "$out"/robot/

# fuzz_scenario: scenario, robot and controller files joined by "#%%" lines, the scenario
# pointing at the other two (r.yaml, c.yaml).
robot=$root/configs/robots/eelume_table1.yaml
n=0
for s in "$root"/scenarios/*/*.yaml; do
  n=$((n + 1))
  ctrl=$(sed -n 's/^controller: *\(controllers\/[a-z0-9_]*\.yaml\).*/\1/p' "$s")
  {
    sed -e 's#^robot: .*#robot: r.yaml#' -e 's#^controller: controllers/.*#controller: c.yaml#' "$s"
    printf '\n#%%%%\n'
    cat "$robot"
    printf '\n#%%%%\n'
    if [ -n "$ctrl" ]; then cat "$root/configs/$ctrl"; fi
  } > "$out/scenario/seed$n.yaml"
done

# fuzz_set: one override per line, against a scenario with file references.
printf '%s\n' 'controller.gains.phi=0.02' > "$out/set/phi"
printf '%s\n' 'integrator.method=cvode_bdf' 'integrator.rtol=1e-8' > "$out/set/cvode"
printf '%s\n' 'initial_state.joint_angles=[0, 0.5, 0, 0, 0, 0, 0, 0]' > "$out/set/joints"
printf '%s\n' 'control_timing={mode: sampled, rate_hz: 200}' > "$out/set/timing"
printf '%s\n' 'robot.fluid.gravity_m_s2=9.81' 'kinematic_control.tasks[0].gain[1]=2' > "$out/set/inline"

# fuzz_hdf5: a short run file and the smallest regression references.
"$sim" run "$root/scenarios/examples/open_loop_surge.yaml" --set duration_s=0.2 \
  --set output.rate_hz=20 --set output.links=false -q -o "$out/hdf5/short.h5"
cp "$root"/tests/data/paper_short/fig2_smc.h5 "$out/hdf5/"
