#!/usr/bin/env bash
# Builds Foresight and runs every test: first a normal optimised build (build/), then the same
# suite built with AddressSanitizer and UndefinedBehaviorSanitizer (build-sanitize/).
#   scripts/test.sh                 both passes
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

run_suite build -DCMAKE_BUILD_TYPE=RelWithDebInfo
if [ "${1:-}" != "--no-sanitize" ]; then
  # The sanitizer pass needs no benchmarks; halt_on_error makes any report fail the test. -O1 with
  # line tables only keeps CI's build time down; the reports still name file and line. At -O1,
  # GCC 12 reports std::variant's vector member as maybe-uninitialized (a known false positive
  # that depends on the optimisation level); the -O2 pass keeps that warning as an error.
  ASAN_OPTIONS=detect_leaks=1:halt_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    run_suite build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG -Wno-maybe-uninitialized" \
    -DFORESIGHT_SANITIZE=ON -DFORESIGHT_BUILD_BENCHMARKS=OFF
fi
