#!/usr/bin/env bash
# Prints the path of a Python interpreter that can import what the plot scripts
# need (matplotlib, numpy, yaml). The python3 first on PATH may be a separate
# install (pyenv, conda, venv) that does not see Debian's python3-* packages,
# so Debian's /usr/bin/python3 is tried before it. $HOCBF_PYTHON overrides both.
set -uo pipefail

candidates=()
if [ -n "${HOCBF_PYTHON:-}" ]; then candidates+=("$HOCBF_PYTHON"); fi
candidates+=(/usr/bin/python3 python3)

tried=()
for candidate in "${candidates[@]}"; do
  path="$(command -v "$candidate" 2>/dev/null)" || { tried+=("$candidate (not found)"); continue; }
  if "$path" -c 'import matplotlib, numpy, yaml' >/dev/null 2>&1; then
    echo "$path"
    exit 0
  fi
  tried+=("$path (cannot import matplotlib, numpy, yaml)")
done

{
  echo "find_python: no Python interpreter can import matplotlib, numpy and yaml."
  for t in "${tried[@]}"; do echo "  tried: $t"; done
  echo "  install the Debian packages python3-matplotlib python3-numpy python3-yaml"
  echo "  (scripts/setup.sh does), or point HOCBF_PYTHON at an interpreter that has them."
} >&2
exit 1
