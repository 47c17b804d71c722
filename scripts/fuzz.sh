#!/usr/bin/env bash
# scripts/fuzz.sh TARGET SECONDS [LIBFUZZER_FLAG...]
# Runs the libFuzzer target TARGET (scenario, sweep, states or expression; tests/fuzz/)
# for SECONDS seconds, building it first into build-fuzz/ with clang if needed.
# New interesting inputs go to a working corpus outside the repository
# ($HOCBF_FUZZ_WORK/TARGET, default /tmp/hocbf-fuzz/TARGET); the committed
# seeds in tests/fuzz/corpus/TARGET are read, never written. A crash, hang,
# leak or broken invariant is saved under tests/fuzz/crashers/TARGET/, where
# the test suite replays it (fuzz_replay.TARGET) until it is fixed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
usage() {
  echo "usage: scripts/fuzz.sh TARGET SECONDS [LIBFUZZER_FLAG...]  (TARGET: scenario, sweep, states, expression)" >&2
  exit 2
}
[ $# -ge 2 ] || usage
target="$1"
seconds="$2"
shift 2
case "$target" in scenario | sweep | states | expression) ;; *) usage ;; esac
[[ "$seconds" =~ ^[0-9]+$ ]] || usage

"$root/scripts/setup.sh"
build="${FUZZ_BUILD_DIR:-$root/build-fuzz}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER=clang++-14 -DHOCBF_BUILD_FUZZ=ON -DHOCBF_BUILD_TESTS=OFF \
    -DHOCBF_BUILD_BENCH=OFF >/dev/null
fi
cmake --build "$build" --target "fuzz_$target" -j "$(nproc)"

work="${HOCBF_FUZZ_WORK:-/tmp/hocbf-fuzz}/$target"
crashers="$root/tests/fuzz/crashers/$target"
mkdir -p "$work/corpus" "$crashers"
cd "$work"
echo "fuzz: $target for $seconds s; working corpus $work/corpus; findings go to $crashers/" >&2
status=0
# -timeout: an input slower than 25 s counts as a hang (validation of the
# slowest legitimate scenario takes well under a second under the sanitizers).
"$build/bin/fuzz_$target" -max_total_time="$seconds" -timeout=25 -max_len=4096 \
  -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$crashers/" "$@" \
  "$work/corpus" "$root/tests/fuzz/corpus/$target" || status=$?
if [ "$status" -ne 0 ]; then
  echo "fuzz: $target found a problem (exit $status); the input is in $crashers/:" >&2
  ls -t "$crashers" | head -n 3 >&2
fi
exit "$status"
