#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, runs ctest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
build_log="$(mktemp)"
trap 'rm -f "$build_log"' EXIT
"$root/scripts/build.sh" 2>&1 | tee "$build_log"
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
