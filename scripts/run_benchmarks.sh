#!/usr/bin/env bash
# Builds the Release benchmarks and runs them with repetitions, printing medians and saving the
# full JSON reports under results/bench/. Benchmarks are not tests: run them on a quiet machine
# and compare numbers from one run only.
#
#   scripts/run_benchmarks.sh [BUILD_DIR]     (default: build)
set -euo pipefail
root_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${1:-build}
cd "$root_dir"
bash scripts/setup.sh "$build_dir"
cmake --build "$build_dir" -j2 --target aiauv_bench aiauv_bench_sim
mkdir -p results/bench
"$build_dir/bench/aiauv_bench" --benchmark_repetitions=7 --benchmark_report_aggregates_only=true \
  --benchmark_out=results/bench/dynamics.json --benchmark_out_format=json
"$build_dir/bench/aiauv_bench_sim" --benchmark_report_aggregates_only=true \
  --benchmark_out=results/bench/simulator.json --benchmark_out_format=json
echo "reports: results/bench/dynamics.json results/bench/simulator.json"
