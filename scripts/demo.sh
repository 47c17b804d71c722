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
picture=""
if py="$("$root/scripts/find_python.sh" 2>/dev/null)"; then
  "$py" "$root/scripts/plot_trajectory.py" "$out/fig1_hocbf" "$out/fig2_homrcbf" \
    -o "$out/fig1_fig2.png" --labels "HOCBF,HO-MR-CBF" --box-eps 1 --panels \
    --title "Figs. 1 and 2: HOCBF vs HO-MR-CBF under a 1 m bias"
  picture="$out/fig1_fig2.png"
else
  echo "demo: no Python with matplotlib (scripts/setup.sh installs python3-matplotlib); skipping the picture" >&2
fi
echo "demo outputs:"
for fig in fig1_hocbf fig2_homrcbf; do
  echo "  $out/$fig/trajectory.csv"
  echo "  $out/$fig/summary.yaml"
done
[ -n "$picture" ] && echo "  $picture (true paths solid, estimates dashed, 1 m error boxes)"
exit 0
