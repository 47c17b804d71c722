#!/usr/bin/env bash
# Installs exactly the Debian packages hocbf-sim needs; does nothing when they are present.
#   scripts/setup.sh           the build, test and plot packages, and the Python module's
#                              (pybind11, headers, pytest; scipy for scripts/bench_python.py;
#                              venv, pip, setuptools for its pip install; sympy for
#                              hocbf.System and hocbf.Barrier from sympy, docs/python.md)
#   scripts/setup.sh --slurm   also Slurm and munge, for scripts/slurm_local.sh (ctest -L slurm)
set -euo pipefail
PACKAGES=(
  cmake g++ make ninja-build pkg-config
  libeigen3-dev libsundials-dev libnlopt-dev libnlopt-cxx-dev libyaml-cpp-dev libcli11-dev
  libgtest-dev libbenchmark-dev
  clang-14 libclang-rt-14-dev
  python3 python3-matplotlib python3-numpy python3-yaml parallel
  pybind11-dev python3-dev python3-pytest python3-scipy python3-venv python3-pip python3-setuptools
  python3-sympy
)
for arg in "$@"; do
  case "$arg" in
    --slurm) PACKAGES+=(slurm-wlm munge) ;;
    *) echo "setup: unknown option '$arg' (expected --slurm)" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "setup: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
