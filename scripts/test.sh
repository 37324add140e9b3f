#!/usr/bin/env bash
# Builds Foresight and runs its tests in three passes:
#   1. a normal optimised build (build/) and every test;
#   2. the same suite built with AddressSanitizer and UndefinedBehaviorSanitizer (build-sanitize/);
#   3. ThreadSanitizer (build-tsan/): only the tests that plan on several threads (CTest label
#      `threads`: the 1, 2 and 4 thread runs of a multi-agent bench, the run loop's thread-count
#      test, the planning pool's tests, the plugins' conformance threads checks) and only what
#      they need (the target `thread_tests`).
#   scripts/test.sh                 all three passes
#   scripts/test.sh --no-sanitize   the normal pass only
set -euo pipefail
cd "$(dirname "$0")/.."

"$(pwd)/scripts/install-dependencies.sh"

jobs=$(nproc)
run_suite() {
  local build_dir=$1
  shift
  cmake -S . -B "$build_dir" -G Ninja "$@"
  cmake --build "$build_dir" -j "$jobs"
  ctest --test-dir "$build_dir" --output-on-failure -j "$jobs"
}

# The sanitizer passes need no benchmarks; halt_on_error makes any report fail the test. -O1 with
# line tables only keeps CI's build time down; the reports still name file and line. At -O1,
# GCC 12 reports std::variant's vector member as maybe-uninitialized (a known false positive
# that depends on the optimisation level); the -O2 pass keeps that warning as an error.
sanitizer_flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG -Wno-maybe-uninitialized"
  -DFORESIGHT_BUILD_BENCHMARKS=OFF)

run_suite build -DCMAKE_BUILD_TYPE=RelWithDebInfo
if [ "${1:-}" != "--no-sanitize" ]; then
  ASAN_OPTIONS=detect_leaks=1:halt_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    run_suite build-sanitize "${sanitizer_flags[@]}" -DFORESIGHT_SANITIZE=ON
  # A report inside a bench run ends that run's process; the test then fails with the report's
  # tail as the run's detail. second_deadlock_stack: a lock-order report shows where both locks
  # were taken.
  cmake -S . -B build-tsan -G Ninja "${sanitizer_flags[@]}" -DFORESIGHT_SANITIZE_THREAD=ON
  cmake --build build-tsan -j "$jobs" --target thread_tests
  TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
    ctest --test-dir build-tsan --output-on-failure -j "$jobs" -L threads --no-tests=error
fi
