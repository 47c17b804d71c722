#!/usr/bin/env bash
# The README's run command: builds if needed, runs the paper's default
# scenario (Fig. 2, HO-MR-CBF) and its HOCBF counterpart (Fig. 1), and prints
# where the outputs are.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
if [ ! -x "$build/bin/hocbf-sim" ]; then
  "$root/scripts/setup.sh"
  "$root/scripts/build.sh"
fi
out="${1:-$root/out/demo}"
mkdir -p "$out"
for fig in fig1_hocbf fig2_homrcbf; do
  "$build/bin/hocbf-sim" run "$root/configs/paper/$fig.yaml" -o "$out/$fig"
done
echo "demo outputs:"
for fig in fig1_hocbf fig2_homrcbf; do
  echo "  $out/$fig/trajectory.csv"
  echo "  $out/$fig/summary.yaml"
done
