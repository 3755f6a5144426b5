#!/usr/bin/env bash
# Builds aiauv-sim and its tests with AddressSanitizer + UndefinedBehaviorSanitizer
# (-DAIAUV_SANITIZE=ON, -O1 -g1) into build-sanitize/ and runs the tests under them.
#
#   scripts/sanitize.sh                  # build and run everything (docs/reliability.md)
#   scripts/sanitize.sh -R SimCli        # extra arguments go to ctest
#   scripts/sanitize.sh --unit           # only the libraries, aiauv-sim, the test plug-ins and
#                                        # aiauv_tests, and the unit tests (ctest -L unit): .ci/run
#
# Environment: JOBS (default: the number of cores), BUILD_DIR (default build-sanitize).
# Any sanitizer report fails its test (UBSan does not recover; ASan halts at the first error,
# leaks included). The allocation-counting tests skip themselves under ASan.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${BUILD_DIR:-$root/build-sanitize}
jobs=${JOBS:-$(nproc 2>/dev/null || echo 2)}
unit=0
if [ "${1:-}" = --unit ]; then
  unit=1
  shift
fi

# The optimisation level is AIAUV_SANITIZE_OPT_FLAGS (CMakeLists.txt, default -O1 -g1): without
# -ffast-math and -march it should not change floating-point results, so the paper regressions
# are compared with the references of the -O3 Release build as they are.
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DAIAUV_SANITIZE=ON \
  -DAIAUV_BUILD_BENCHMARKS=OFF >/dev/null
if [ $unit = 1 ]; then
  cmake --build "$build" -j"$jobs" --target aiauv_tests
else
  cmake --build "$build" -j"$jobs"
fi

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# Instrumented runs are several times slower: generous per-test timeouts.
if [ $unit = 1 ]; then
  ctest --test-dir "$build" --output-on-failure -j"$jobs" --timeout 3600 -L unit "$@"
else
  ctest --test-dir "$build" --output-on-failure -j"$jobs" --timeout 3600 "$@"
fi
