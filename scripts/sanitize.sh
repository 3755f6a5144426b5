#!/usr/bin/env bash
# Builds aiauv-sim and its tests with AddressSanitizer + UndefinedBehaviorSanitizer
# (-DAIAUV_SANITIZE=ON) into build-sanitize/ and runs the whole ctest suite under them.
#
#   scripts/sanitize.sh                  # build and run everything (~1 h on 2 cores)
#   scripts/sanitize.sh -R SimCli        # extra arguments go to ctest
#
# Environment: JOBS (default: the number of cores), BUILD_DIR (default build-sanitize).
# Any sanitizer report fails its test (UBSan does not recover; ASan halts at the first error,
# leaks included). The allocation-counting tests skip themselves under ASan.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${BUILD_DIR:-$root/build-sanitize}
jobs=${JOBS:-$(nproc 2>/dev/null || echo 2)}

# Release optimisation keeps the paper regressions' floating-point results those of the
# reference build; the sanitizers do not change them.
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DAIAUV_SANITIZE=ON \
  -DAIAUV_BUILD_BENCHMARKS=OFF
cmake --build "$build" -j"$jobs"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# Instrumented runs are several times slower: generous per-test timeouts.
ctest --test-dir "$build" --output-on-failure -j"$jobs" --timeout 3600 "$@"
