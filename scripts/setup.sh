#!/usr/bin/env bash
# Installs every system dependency of aiauv-sim from Debian 12's packages (idempotent: quiet
# and fast when everything is already there), then configures a Release build in build/.
#
#   scripts/setup.sh [BUILD_DIR]      (default: build)
#
# Environment: AIAUV_SKIP_APT=1 skips the package step (e.g. on a machine you do not own).
set -euo pipefail

# munge and slurm-wlm: tests/slurm/real_slurm_test.sh starts its own private munged, slurmctld
# and slurmd (the packages' system services are not used).
packages=(
  g++ make cmake git pkg-config ca-certificates
  libeigen3-dev libsundials-dev libyaml-cpp-dev libhdf5-dev zlib1g-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-h5py python3-numpy python3-matplotlib python3-yaml python3-jsonschema
  python3-dev pybind11-dev python3-pytest
  parallel munge slurm-wlm
  libjs-three chromium python3-pil ffmpeg
)

root_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${1:-build}

if [ "${AIAUV_SKIP_APT:-0}" != 1 ]; then
  missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    sudo=""
    if [ "$(id -u)" -ne 0 ]; then
      command -v sudo >/dev/null 2>&1 || { echo "setup: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
      sudo=sudo
    fi
    echo "setup: installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    $sudo apt-get update -qq
    $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  fi
fi

cd "$root_dir"
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
else
  cmake "$build_dir" >/dev/null
fi
echo "setup: configured $build_dir (Release); build with: cmake --build $build_dir -j2"
