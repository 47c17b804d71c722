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
  BUILD_DIR="$build" "$root/scripts/build.sh" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DHOCBF_SANITIZE=ON -DHOCBF_BUILD_BENCH=OFF
  cd "$build"
  # The label `study` (StudyRandomBias, 40 closed-loop runs) takes a third of
  # the sanitized suite's time; the normal suite runs it.
  ctest --output-on-failure -j "$(nproc)" -LE study "$@"
  echo "sanitize: not run here: label study (StudyRandomBias.*, in the normal suite);" \
    "skipped by design, since they replace operator new or malloc, which ASan owns:" \
    "test_control_alloc, test_closed_loop_alloc, test_sim_no_allocation"
  exit 0
fi
"$root/scripts/build.sh"
build="${BUILD_DIR:-$root/build}"
cd "$build"
status=0
ctest --output-on-failure -j "$(nproc)" "$@" || status=$?
# ctest shows nothing of a skipped test but its name: print the reasons the tests gave.
grep -hE '^[a-z_]+: (SKIPPED|to run it): ' Testing/Temporary/LastTest.log 2>/dev/null || true
exit "$status"
