#!/usr/bin/env bash
# Builds Release and runs every Google Benchmark program under bench/, printing
# one table per program. Extra arguments go to every program
# (e.g. --benchmark_filter=Filter). Not part of the test suite.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
"$root/scripts/setup.sh"
"$root/scripts/build.sh" -DHOCBF_BUILD_BENCH=ON >/dev/null
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
for program in "$build"/bin/bench_*; do
  [ -x "$program" ] || continue
  echo
  echo "== $(basename "$program")"
  "$program" --benchmark_counters_tabular=true "$@"
done
