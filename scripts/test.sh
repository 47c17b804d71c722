#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, runs ctest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
build="${BUILD_DIR:-$root/build}"
cd "$build"
status=0
ctest --output-on-failure -j "$(nproc)" "$@" || status=$?
# ctest shows nothing of a skipped test but its name: print the reasons the tests gave.
grep -hE '^[a-z_]+: (SKIPPED|to run it): ' Testing/Temporary/LastTest.log 2>/dev/null || true
exit "$status"
