#!/usr/bin/env bash
# The benchmarks (bench/, Google Benchmark). Not part of the test suite.
#
#   scripts/bench.sh [ARGS...]
#       builds Release with the benchmarks and runs every bench_* program,
#       printing one table per program; ARGS go to every program
#       (e.g. --benchmark_filter=Filter).
#   scripts/bench.sh --report [OUT.md] [--update-docs]
#       builds the benchmarks and hocbf-sim only, then runs
#       scripts/bench_report.py: the fixed set of benchmarks and commands
#       whose tables the docs quote, printed as Markdown with the date, the
#       commit, the machine and its load before and after (to OUT.md, else
#       stdout). --update-docs also rewrites the docs' marked blocks
#       (<!-- bench-report: NAME --> ... <!-- /bench-report -->) in place.
#       About 5 minutes on the project's 2-core machine when it is idle.
#
# BUILD_DIR overrides build/ (an existing build folder keeps its settings;
# -DHOCBF_BUILD_BENCH=ON is added).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
programs=(bench_loop bench_mpc bench_filter bench_bound_map bench_estimation bench_expression)

if [ "${1:-}" = "--report" ]; then
  shift
  out=()
  update=()
  for arg in "$@"; do
    case "$arg" in
      --update-docs) update=(--update-docs) ;;
      -*) echo "bench.sh: unknown option '$arg' (expected --update-docs)" >&2; exit 2 ;;
      *) out=(-o "$arg") ;;
    esac
  done
  generator=()
  if [ ! -f "$build/CMakeCache.txt" ] && command -v ninja >/dev/null; then generator=(-G Ninja); fi
  cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DHOCBF_BUILD_BENCH=ON >/dev/null
  targets=("${programs[@]}" hocbf-sim)
  # the Python module, for scripts/bench_python.py's block (when pybind11 was found)
  # (grep reads the whole list: with -q it would stop early, and cmake's
  # SIGPIPE would fail the pipeline under pipefail)
  if cmake --build "$build" --target help | grep '^hocbf_python:' >/dev/null; then
    targets+=(hocbf_python)
  fi
  cmake --build "$build" -j "$(nproc)" --target "${targets[@]}" >/dev/null
  build_type="$(sed -n 's/^CMAKE_BUILD_TYPE:STRING=//p' "$build/CMakeCache.txt")"
  compiler="$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")"
  info="${build_type:-default} build, $("$compiler" --version | head -1)"
  python="$("$root/scripts/find_python.sh")"
  exec "$python" "$root/scripts/bench_report.py" run "$build" --build-info "$info" \
    "${out[@]}" "${update[@]}"
fi

"$root/scripts/setup.sh"
"$root/scripts/build.sh" -DHOCBF_BUILD_BENCH=ON >/dev/null
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
for program in "$build"/bin/bench_*; do
  [ -x "$program" ] || continue
  echo
  echo "== $(basename "$program")"
  "$program" --benchmark_counters_tabular=true "$@"
done
