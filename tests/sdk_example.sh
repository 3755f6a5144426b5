#!/usr/bin/env bash
# The installed SDK end to end (docs/extending.md): installs the build into a temporary prefix,
# configures and builds examples/custom_law/ against it with find_package(aiauv), and runs the
# example's two scenarios with the installed aiauv-sim:
#  1. the install holds the binary, the public headers (no private src/ header), the libraries,
#     share/aiauv/configs and scenarios, and the CMake package with its version file;
#  2. the installed aiauv-sim finds robots/ and tasks/ in the installation's share/aiauv/configs;
#  3. the example's program (aiauv::aiauv) loads a scenario naming the example's plug-in;
#  4. both runs complete and every task ends within 1e-3 (m or rad) of its set-point but
#     joint_centre, the lowest priority (as tests/vms_regression.sh).
#
#   tests/sdk_example.sh BUILD_DIR CXX_COMPILER
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 BUILD_DIR CXX_COMPILER" >&2; exit 2; }
build=$1 cxx=$2
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
unset AIAUV_CONFIG_PATH

echo "== install into $prefix"
cmake --install "$build" --prefix "$prefix" > "$work/install.log"
for f in bin/aiauv-sim include/aiauv/control/velocity_law_plugin.hpp lib/libaiauv_app.a \
         lib/libaiauv_math.a lib/cmake/aiauv/aiauvConfig.cmake \
         lib/cmake/aiauv/aiauvConfigVersion.cmake share/aiauv/configs/robots/eelume_table1.yaml \
         share/aiauv/scenarios/paper/fig2_smc.yaml; do
  [ -e "$prefix/$f" ] || { echo "missing from the install: $f" >&2; exit 1; }
done
if find "$prefix/include" -path '*/io/yaml_reader.hpp' -o -path '*/app/velocity_law_plugin.hpp' \
   | grep -q .; then
  echo "a private header of src/ was installed" >&2; exit 1
fi

echo "== configure and build examples/custom_law against the install"
cp -r "$root/examples/custom_law" "$work/custom_law"
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$work/custom_law" -B "$work/custom_law/build" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_CXX_COMPILER="$cxx" "${launcher[@]}" -DCMAKE_PREFIX_PATH="$prefix" > "$work/configure.log" \
  || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/custom_law/build" -j2 > "$work/build.log" || { cat "$work/build.log"; exit 1; }

sim=$prefix/bin/aiauv-sim
cd "$work/custom_law/scenarios"
echo "== the installed aiauv-sim reads the installation's configs"
"$sim" validate paper_pd.yaml | tee "$work/validate.txt"
grep -q "robot: robots/eelume_table1.yaml -> $prefix/share/aiauv/configs/robots/eelume_table1.yaml (the installation's share/aiauv/configs/ directory)" "$work/validate.txt" \
  || { echo "robots/ not found in the installation's configs" >&2; exit 1; }
echo "== the example's program on the installed libraries"
"$work/custom_law/build/check_scenario" uvms_pd.yaml | tee "$work/check.txt"
grep -q "uvms_pd: controller plugin (pd_restoring from $work/custom_law/build/libpd_restoring_law.so)" "$work/check.txt"

failed=0
for name in paper_pd uvms_pd; do
  echo "== $name"
  "$sim" run "$name.yaml" -q
  "$sim" summary "$name.h5" --format csv > "$work/$name.csv"
  awk -F, -v tol=1e-3 -v skip='^joint_centre\.' -f "$root/tests/support/final_errors_within.awk" \
    "$work/$name.csv" || failed=1
done
exit $failed
