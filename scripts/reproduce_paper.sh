#!/usr/bin/env bash
# Every figure of the paper's Section IV: runs, maps and plots into one folder
# (default out/paper). docs/paper-reproduction.md discusses the results.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
out="${1:-$root/out/paper}"
if [ ! -x "$build/bin/hocbf-sim" ]; then
  "$root/scripts/setup.sh"
  "$root/scripts/build.sh"
fi
sim="$build/bin/hocbf-sim"
cfg="$root/configs/paper"
py="$("$root/scripts/find_python.sh")"
mkdir -p "$out"

echo "== Figs. 1 and 2: HOCBF and HO-MR-CBF under a constant 1 m bias"
"$sim" run "$cfg/fig1_hocbf.yaml" -o "$out/fig1_hocbf"
"$sim" run "$cfg/fig2_homrcbf.yaml" -o "$out/fig2_homrcbf"
"$py" "$root/scripts/plot_trajectory.py" "$out/fig1_hocbf" -o "$out/fig1.png" \
  --labels "HOCBF p=1.5" --title "Fig. 1: HOCBF, 1 m bias" --panels --box-eps 1
"$py" "$root/scripts/plot_trajectory.py" "$out/fig2_homrcbf" -o "$out/fig2.png" \
  --labels "HO-MR-CBF p=1.5" --title "Fig. 2: HO-MR-CBF, 1 m bias, eps = 1" --panels
"$py" "$root/scripts/plot_trajectory.py" "$out/fig1_hocbf" "$out/fig2_homrcbf" -o "$out/fig1_fig2.png" \
  --labels "HOCBF,HO-MR-CBF" --title "Figs. 1 and 2: HOCBF vs HO-MR-CBF under a 1 m bias" --panels --box-eps 1

echo "== Fig. 3: HO-MR-CBF over penalties"
"$sim" sweep "$cfg/fig3_penalty_sweep.yaml" -o "$out/fig3" -q
runs=() labels=()
while IFS=, read -r run p _; do
  [ "$run" = "run" ] && continue
  runs+=("$out/fig3/runs/$(printf 'run-%06d' "$run")")
  labels+=("p=$p")
done < "$out/fig3/sweep.csv"
"$py" "$root/scripts/plot_trajectory.py" "${runs[@]}" -o "$out/fig3.png" \
  --labels "$(IFS=,; echo "${labels[*]}")" --title "Fig. 3: HO-MR-CBF, penalties" --box-every 2

echo "== Figs. 4 and 5: error-bound maps"
for map in fig4a_bound_map fig4b_bound_map fig5_bound_map_high_limits; do
  "$sim" bound-map "$cfg/$map.yaml" -o "$out/$map"
done
"$py" "$root/scripts/plot_bound_map.py" "$out/fig4a_bound_map" "$out/fig4b_bound_map" \
  -o "$out/fig4.png" --column both
"$py" "$root/scripts/plot_bound_map.py" "$out/fig4a_bound_map" "$out/fig5_bound_map_high_limits" \
  -o "$out/fig5.png" --column both

echo "== MR-CBF (relative degree 1) on this barrier"
if "$sim" validate "$cfg/fig2_homrcbf.yaml" --set filter.type=mr-cbf 2> "$out/mr-cbf.txt"; then
  echo "unexpected: mr-cbf was accepted" >&2
  exit 1
fi
cat "$out/mr-cbf.txt"

echo
echo "== Closest approaches (m; negative = inside the obstacle)"
for run in fig1_hocbf fig2_homrcbf; do
  printf '%-14s %s\n' "$run" "$(grep -E '^(min_distance|min_distance_hat|collided):' "$out/$run/summary.yaml" | tr '\n' ' ')"
done
echo "fig3 (penalty, min_distance, min_distance_hat):"
cut -d, -f2,7,8 "$out/fig3/sweep.csv"
echo
echo "outputs in $out: fig1.png fig2.png fig1_fig2.png fig3.png fig4.png fig5.png and the run folders"
