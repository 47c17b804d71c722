#!/usr/bin/env bash
# Configures and builds Release into build/ (BUILD_DIR overrides). Extra
# arguments go to cmake's configure step (scripts/test.sh --sanitize uses that).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
# A new build folder uses Ninja when it is installed (scripts/setup.sh
# installs it): it compiles a target's files while the libraries they link
# are still being built, which make does not, and that keeps both cores busy.
# An existing folder keeps the generator it was made with.
generator=()
if [ ! -f "$build/CMakeCache.txt" ] && command -v ninja >/dev/null; then
  generator=(-G Ninja)
fi
cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$build" -j "$(nproc)"
