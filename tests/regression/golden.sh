#!/usr/bin/env bash
# Golden-file regression of the paper runs (tests/regression/golden/).
#   golden.sh check CASE       run CASE and compare it with its golden CSV
#   golden.sh regenerate       rewrite every paper golden CSV on purpose (review the diff!)
#   golden.sh regenerate-bench rewrite the benchmark golden CSVs only (bench_*.csv)
#   golden.sh check-slsqp CASE run an MPC case with controller.algorithm LD_SLSQP and
#                              compare it with golden/nlopt_slsqp/CASE.csv (the goldens
#                              of the NLopt default before box_ddp, kept byte for byte)
#   golden.sh solver-change CASE  run an MPC case with both solvers, check each against
#                              its golden, print the largest difference of every column
#                              and of min_distance between the two, and fail when
#                              min_distance moved by more than 0.01 m or a collision
#                              appeared or vanished
#   golden.sh regenerate-slsqp rewrite golden/nlopt_slsqp/ (only if the NLopt path changes)
#   golden.sh regenerate-baselines  rewrite the baseline filters' golden CSVs only
#   golden.sh regenerate-estimation  rewrite the estimators' golden CSVs only
#                              (estimation_ekf, estimation_ukf)
# Cases: fig1 fig2 fig3 fig4a fig5 filter_hocbf filter_homrcbf (see run_case),
# and the benchmark scenarios of configs/benchmarks/ (their trajectory.csv):
# bench_acc bench_acc_gap_bias bench_double_integrator
# bench_double_integrator_bias bench_dubins_car bench_dubins_car_bias, and
# bench_unicycle, which is the Fig. 2 scenario and so is compared with the
# paper's golden/fig2.csv (no file of its own). The baseline filters
# (docs/baselines.md) have one `filter` case each, on the Fig. 2 scenario
# with the type and its parameters set (baseline_sets):
# filter_inflated filter_issf filter_tissf filter_rcbf filter_trcbf.
# The estimators (docs/estimation.md): estimation_ekf and estimation_ukf, the
# trajectory.csv of configs/examples/estimation_ekf.yaml with each estimator
# (with its nis, alarm, nees, cov_trace and eps columns).
# The filter cases run `hocbf-sim filter` on fixtures/filter_states.csv: 80
# estimates outside the obstacle, headed roughly at it, with random u_perf in
# the box (drawn once, committed as data). Comparison: column by
# column with hocbf-csv-compare, |actual - golden| <= ABS + REL |golden|,
# ABS = REL = 1e-6 (integer cells such as feasible exactly). The tolerance
# allows for last-bit differences of another libm or CPU that SLSQP and the
# MPC may amplify; any change of behaviour is far larger.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
bin="${HOCBF_BIN:-$root/build/bin}"
golden="$here/golden"
ABS=1e-6
REL=1e-6

# The MPC's wall-clock cap (controller.max_time, 1 s by default) is a safety
# net that the evaluation cap beats on any sane machine; a check on a
# starved one (a loaded CI, the sanitized suite) must not depend on it, so
# the checked runs raise it out of the way. Where it does not bind (always,
# when the goldens were made) the output is the same bytes.
# The cases whose result depends on the MPC solver (the others use no MPC:
# bound maps, the filter command, ACC's CLF-QP, the Dubins car's go-to-goal law).
mpc_cases="fig1 fig2 fig3 bench_double_integrator bench_double_integrator_bias"

# baseline_sets TYPE: the --set arguments of a baseline filter's golden case
# (parameters of the size that makes each term matter near the obstacle).
baseline_sets() {
  case "$1" in
    inflated) echo "--set filter.type=inflated" ;;
    issf) echo "--set filter.type=issf --set filter.epsilon=0 --set filter.issf.epsilon=20" ;;
    tissf) echo "--set filter.type=tissf --set filter.epsilon=0 --set filter.tissf.eps0=20 --set filter.tissf.beta=0.1" ;;
    rcbf) echo "--set filter.type=rcbf --set filter.epsilon=0 --set filter.rcbf.k1=0.5 --set filter.rcbf.k2=0.02" ;;
    trcbf) echo "--set filter.type=trcbf --set filter.epsilon=0 --set filter.trcbf.k1=0.5 --set filter.trcbf.k2=0.02" \
                "--set filter.trcbf.eps0=1 --set filter.trcbf.beta=0.1" ;;
  esac
}

# run_case CASE DIR: writes CASE's CSV to DIR/CASE.csv (and the run's summary.yaml
# to DIR/run/, or the sweep's to DIR/sweep/). With solver=LD_SLSQP in the
# environment the MPC runs with that NLopt algorithm instead of the default.
run_case() {
  local name="$1" dir="$2" cfg="$root/configs/paper"
  local no_clock=(--set controller.max_time=60)
  [ -n "${solver:-}" ] && no_clock+=(--set "controller.algorithm=$solver")
  case "$name" in
    fig1) "$bin/hocbf-sim" run "$cfg/fig1_hocbf.yaml" -o "$dir/run" -q "${no_clock[@]}"
          cp "$dir/run/trajectory.csv" "$dir/$name.csv" ;;
    fig2) "$bin/hocbf-sim" run "$cfg/fig2_homrcbf.yaml" -o "$dir/run" -q "${no_clock[@]}"
          cp "$dir/run/trajectory.csv" "$dir/$name.csv" ;;
    fig3) # The sweep file with the same cap raised (a sweep takes no --set).
          local set="controller.max_time: 60"
          [ -n "${solver:-}" ] && set="$set, controller.algorithm: $solver"
          sed -e "s|^base: fig2_homrcbf.yaml|base: $cfg/fig2_homrcbf.yaml\nset: {$set}|" \
            "$cfg/fig3_penalty_sweep.yaml" > "$dir/fig3.yaml"
          grep -q "^set: {$set}" "$dir/fig3.yaml"
          "$bin/hocbf-sim" sweep "$dir/fig3.yaml" -o "$dir/sweep" -q -j 2
          cp "$dir/sweep/sweep.csv" "$dir/$name.csv" ;;
    fig4a|fig5)
          local file=fig4a_bound_map
          [ "$name" = fig5 ] && file=fig5_bound_map_high_limits
          "$bin/hocbf-sim" bound-map "$cfg/$file.yaml" -o "$dir/map" -q \
            --set "bound_map.x=[0, 20, 21]" --set "bound_map.y=[2, 22, 21]"
          cp "$dir/map/bound_map.csv" "$dir/$name.csv" ;;
    filter_hocbf|filter_homrcbf)
          local file=fig1_hocbf
          [ "$name" = filter_homrcbf ] && file=fig2_homrcbf
          "$bin/hocbf-sim" filter "$cfg/$file.yaml" --states "$here/fixtures/filter_states.csv" \
            -o "$dir/$name.csv" ;;
    filter_inflated|filter_issf|filter_tissf|filter_rcbf|filter_trcbf)
          local sets
          read -r -a sets <<< "$(baseline_sets "${name#filter_}")"
          "$bin/hocbf-sim" filter "$cfg/fig2_homrcbf.yaml" --states "$here/fixtures/filter_states.csv" \
            -o "$dir/$name.csv" "${sets[@]}" ;;
    estimation_ekf|estimation_ukf)
          "$bin/hocbf-sim" run "$root/configs/examples/estimation_ekf.yaml" -o "$dir/run" -q \
            --set "estimator.type=${name#estimation_}" "${no_clock[@]}"
          cp "$dir/run/trajectory.csv" "$dir/$name.csv" ;;
    bench_*)
          "$bin/hocbf-sim" run "$root/configs/benchmarks/${name#bench_}.yaml" -o "$dir/run" -q \
            "${no_clock[@]}"
          cp "$dir/run/trajectory.csv" "$dir/$name.csv" ;;
    *) echo "golden.sh: unknown case $name" >&2; return 2 ;;
  esac
}

# The benchmark cases with a golden file of their own.
bench_cases="bench_acc bench_acc_gap_bias bench_double_integrator bench_double_integrator_bias
bench_dubins_car bench_dubins_car_bias"

# The estimators' cases (docs/estimation.md): configs/examples/estimation_ekf.yaml
# with estimator.type ekf and ukf.
estimation_cases="estimation_ekf estimation_ukf"

# The baseline filters' cases.
baseline_cases="filter_inflated filter_issf filter_tissf filter_rcbf filter_trcbf"

# golden_file CASE: the golden CSV that CASE is compared with.
golden_file() {
  case "$1" in
    bench_unicycle) echo "$golden/fig2.csv" ;;
    *) echo "$golden/$1.csv" ;;
  esac
}

# largest_differences A.csv B.csv: per column, the largest |a - b| over the rows
# (same header and rows), largest first; non-numeric cells count only when they differ.
largest_differences() {
  awk -F, 'NR == FNR { a[FNR] = $0; next }
    FNR == 1 { n = split($0, head, ","); next }
    { split(a[FNR], x, ","); split($0, y, ",")
      for (i = 1; i <= n; ++i) { d = x[i] - y[i]; if (d < 0) d = -d
        if (x[i] != y[i] && d == 0) d = "text"; if (d != "text" && d > m[i]) m[i] = d } }
    END { for (i = 1; i <= n; ++i) printf "%s %.6g\n", head[i], m[i] + 0 }' "$1" "$2" |
    sort -k2,2 -g -r
}

# min_distances DIR CASE: the min_distance of the run (or of each sweep run)
min_distances() {
  if [ "$2" = fig3 ]; then
    awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "min_distance") c = i; next }
      { print $c }' "$1/sweep/sweep.csv"
  else
    awk '$1 == "min_distance:" { print $2 }' "$1/run/summary.yaml"
  fi
}

mode="${1:-}"
case "$mode" in
  check)
    name="${2:?case name}"
    tmp="$(mktemp -d)"
    trap 'rm -rf "$tmp"' EXIT
    run_case "$name" "$tmp"
    "$bin/hocbf-csv-compare" "$(golden_file "$name")" "$tmp/$name.csv" --abs "$ABS" --rel "$REL"
    ;;
  check-slsqp)
    name="${2:?case name}"
    tmp="$(mktemp -d)"
    trap 'rm -rf "$tmp"' EXIT
    solver=LD_SLSQP run_case "$name" "$tmp"
    "$bin/hocbf-csv-compare" "$golden/nlopt_slsqp/$name.csv" "$tmp/$name.csv" --abs "$ABS" --rel "$REL"
    ;;
  solver-change)
    name="${2:?case name}"
    tmp="$(mktemp -d)"
    trap 'rm -rf "$tmp"' EXIT
    mkdir -p "$tmp/ddp" "$tmp/slsqp"
    run_case "$name" "$tmp/ddp"
    solver=LD_SLSQP run_case "$name" "$tmp/slsqp"
    "$bin/hocbf-csv-compare" "$(golden_file "$name")" "$tmp/ddp/$name.csv" --abs "$ABS" --rel "$REL" >/dev/null
    "$bin/hocbf-csv-compare" "$golden/nlopt_slsqp/$name.csv" "$tmp/slsqp/$name.csv" --abs "$ABS" \
      --rel "$REL" >/dev/null
    echo "$name: largest |box_ddp - LD_SLSQP| per column (both runs match their goldens):"
    largest_differences "$tmp/ddp/$name.csv" "$tmp/slsqp/$name.csv" | head -8 | sed 's/^/  /'
    paste <(min_distances "$tmp/ddp" "$name") <(min_distances "$tmp/slsqp" "$name") |
      awk -v name="$name" '{ d = $1 - $2; if (d < 0) d = -d; if (d > m) m = d
          if (($1 < 0) != ($2 < 0)) flip = 1 }
        END { printf "%s: min_distance largest |difference| %.6g m over %d run(s)\n", name, m, NR
              if (m > 0.01) { print name ": min_distance moved by more than 0.01 m"; exit 1 }
              if (flip) { print name ": a collision appeared or vanished"; exit 1 } }'
    ;;
  regenerate-slsqp)
    tmp="$(mktemp -d)"
    trap 'rm -rf "$tmp"' EXIT
    for name in $mpc_cases; do
      solver=LD_SLSQP run_case "$name" "$tmp"
      cp "$tmp/$name.csv" "$golden/nlopt_slsqp/$name.csv"
      echo "wrote $golden/nlopt_slsqp/$name.csv"
    done
    ;;
  regenerate)
    tmp="$(mktemp -d)"
    trap 'rm -rf "$tmp"' EXIT
    for name in fig1 fig2 fig3 fig4a fig5 filter_hocbf filter_homrcbf; do
      run_case "$name" "$tmp"
      cp "$tmp/$name.csv" "$golden/$name.csv"
      echo "wrote $golden/$name.csv"
    done
    ;;
  regenerate-bench)
    tmp="$(mktemp -d)"
    trap 'rm -rf "$tmp"' EXIT
    for name in $bench_cases; do
      run_case "$name" "$tmp"
      cp "$tmp/$name.csv" "$golden/$name.csv"
      echo "wrote $golden/$name.csv"
    done
    ;;
  regenerate-estimation)
    tmp="$(mktemp -d)"
    trap 'rm -rf "$tmp"' EXIT
    for name in $estimation_cases; do
      run_case "$name" "$tmp"
      cp "$tmp/$name.csv" "$golden/$name.csv"
      echo "wrote $golden/$name.csv"
    done
    ;;
  regenerate-baselines)
    tmp="$(mktemp -d)"
    trap 'rm -rf "$tmp"' EXIT
    for name in $baseline_cases; do
      run_case "$name" "$tmp"
      cp "$tmp/$name.csv" "$golden/$name.csv"
      echo "wrote $golden/$name.csv"
    done
    ;;
  *) echo "usage: golden.sh check CASE | check-slsqp CASE | solver-change CASE | regenerate |" \
          "regenerate-bench | regenerate-slsqp | regenerate-baselines | regenerate-estimation" >&2
     exit 2 ;;
esac
