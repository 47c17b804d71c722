#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, runs ctest.
#   scripts/test.sh [CTEST_ARG...]             Release build in build/ (BUILD_DIR overrides)
#   scripts/test.sh --sanitize [CTEST_ARG...]  the same suite built with AddressSanitizer and
#                                              UndefinedBehaviorSanitizer in build-sanitize/
#                                              (SANITIZE_BUILD_DIR overrides)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
if [ "${1:-}" = "--sanitize" ]; then
  shift
  build="${SANITIZE_BUILD_DIR:-$root/build-sanitize}"
  # A memory error, a leak or undefined behaviour ends the program that meets
  # it with a report (UB cannot be recovered from: -fno-sanitize-recover).
  export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1:check_initialization_order=1}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
  # clang (Debian's clang-14, which scripts/setup.sh installs for the fuzz
  # targets too): with the sanitizers it compiles this code base in less than
  # half of GCC's CPU time (docs/testing.md, "Why clang"). -O1 with line tables
  # only: the reports keep file and line. No NDEBUG: every assert runs, Eigen's
  # index and alignment checks among them (docs/testing.md, "What is checked").
  BUILD_DIR="$build" "$root/scripts/build.sh" -DCMAKE_CXX_COMPILER=clang++-14 \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" \
    -DHOCBF_SANITIZE=ON -DHOCBF_BUILD_BENCH=OFF
  cd "$build"
  status=0
  ctest --output-on-failure -j "$(nproc)" "$@" || status=$?
  echo "sanitize: skipped by design, since they replace operator new or malloc, which ASan owns:" \
    "test_control_alloc, test_closed_loop_alloc, test_sim_no_allocation," \
    "SafetyFilter.NoHeapAllocationInOurSolvePath, StreamingAllocation.*, ExpressionAllocation.*;" \
    "since ASan's shadow memory is the resident memory they measure: CliMemory.*;" \
    "since the instrumented module runs in the python.* tests only:" \
    "MovingObstacle.PythonRunsItAndRefusesTheTimelessSafetyFilter"
  exit "$status"
fi
build_log="$(mktemp)"
trap 'rm -f "$build_log"' EXIT
# The benchmarks are not part of the suite (scripts/bench.sh builds and runs
# them): leaving them out keeps the suite's build in its time budget.
"$root/scripts/build.sh" -DHOCBF_BUILD_BENCH=OFF 2>&1 | tee "$build_log"
build="${BUILD_DIR:-$root/build}"
cd "$build"
status=0
ctest --output-on-failure -j "$(nproc)" "$@" || status=$?
# ctest shows nothing of a skipped test but its name: print the reasons the tests gave.
grep -hE '^[a-z_]+: (SKIPPED|to run it): ' Testing/Temporary/LastTest.log 2>/dev/null || true
# The build has no compiler warnings (every target has -Wall -Wextra -Wpedantic
# -Wshadow). A fresh build, as CI's, compiles every file; ccache replays the
# warnings of cached ones; an incremental build shows only what it recompiled.
if grep -q ': warning: ' "$build_log"; then
  echo "test: the build printed $(grep -c ': warning: ' "$build_log") compiler warning(s):" >&2
  grep ': warning: ' "$build_log" | sort -u >&2
  status=1
fi
exit "$status"
