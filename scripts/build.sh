#!/usr/bin/env bash
# Configures and builds Release into build/ (BUILD_DIR overrides). Extra
# arguments go to cmake's configure step (scripts/test.sh --sanitize uses that).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$build" -j "$(nproc)"
