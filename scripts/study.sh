#!/usr/bin/env bash
# Runs a Monte Carlo study of configs/studies/ through `hocbf-sim sweep` and
# prints its report (scripts/study_report.py), which checks the expectation of
# issue 6 and ends with PASS or FAIL.
#
#   scripts/study.sh                    list the studies
#   scripts/study.sh random_bias        one study (out/studies/random_bias/)
#   scripts/study.sh all                every study, one after the other
#   scripts/study.sh random_bias -j 1   extra arguments go to `hocbf-sim sweep`
#   scripts/study.sh baselines -j 2     a folder of sweeps (configs/studies/baselines/):
#                                       each sweep, then scripts/compare_filters.py's
#                                       table and figure (docs/baselines.md)
#   scripts/study.sh estimation -j 2    the same for configs/studies/estimation/, whose
#                                       file `report` names its report script
#                                       (scripts/estimation_report.py, docs/estimation.md)
#
# For a folder study, SEEDS=N runs every sweep with N seeds instead of the
# file's (a trial run; the table says how many runs each point had) and
# KEEP_TRAJECTORIES=1 keeps the runs' trajectories (mean |u - u_perf|).
#
# OUT_DIR (default out/studies) sets where the sweeps go. Exit status: 0 when
# every report passed, 1 when an expectation failed or a run failed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
studies="$root/configs/studies"
out="${OUT_DIR:-$root/out/studies}"

if [ $# -eq 0 ]; then
  echo "usage: scripts/study.sh STUDY|all [hocbf-sim sweep options]"
  echo "studies:"
  for f in "$studies"/*.yaml; do
    echo "  $(basename "$f" .yaml): $(sed -n '1s/^# *//p' "$f")"
  done
  for d in "$studies"/*/; do
    [ -f "$d/README" ] && echo "  $(basename "$d"): $(head -1 "$d/README")"
  done
  exit 0
fi
name="$1"
shift

if [ -d "$studies/$name" ]; then
  [ -x "$build/bin/hocbf-sim" ] || { "$root/scripts/setup.sh"; "$root/scripts/build.sh"; }
  python="$("$root/scripts/find_python.sh")"
  mkdir -p "$out/$name"
  status=0
  for f in "$studies/$name"/*.yaml; do
    sys_name="$(basename "$f" .yaml)"
    sweep="$f"
    if [ -n "${SEEDS:-}" ] || [ -n "${KEEP_TRAJECTORIES:-}" ]; then
      # a copy with the overrides, its base made absolute
      sweep="$out/$name/$sys_name.trial.yaml"
      sed -e "s|^base: |base: $studies/$name/|" \
          ${SEEDS:+-e "s|^seeds: .*|seeds: $SEEDS|"} "$f" > "$sweep"
      [ -n "${KEEP_TRAJECTORIES:-}" ] && echo "keep_trajectories: true" >> "$sweep"
    fi
    echo "== $name/$sys_name"
    start=$(date +%s)
    "$build/bin/hocbf-sim" sweep "$sweep" -o "$out/$name/$sys_name" "$@" || status=1
    echo "$name/$sys_name: $(( $(date +%s) - start )) s"
  done
  if [ -f "$studies/$name/report" ]; then
    # the folder names its own report script (estimation: scripts/estimation_report.py)
    "$python" "$root/scripts/$(head -1 "$studies/$name/report")" "$out/$name" \
      | tee "$out/$name/table.txt" || status=1
  else
    "$python" "$root/scripts/compare_filters.py" "$out/$name" --figure "$out/$name/compare_filters.png" \
      | tee "$out/$name/table.txt" || status=1
  fi
  exit $status
fi

if [ "$name" = all ]; then
  names=()
  for f in "$studies"/*.yaml; do names+=("$(basename "$f" .yaml)"); done
else
  [ -f "$studies/$name.yaml" ] || { echo "study.sh: no study $name in configs/studies/" >&2; exit 2; }
  names=("$name")
fi

if [ ! -x "$build/bin/hocbf-sim" ]; then
  "$root/scripts/setup.sh"
  "$root/scripts/build.sh"
fi
python="$("$root/scripts/find_python.sh")"

status=0
for n in "${names[@]}"; do
  echo "== $n"
  sweep_status=0
  "$build/bin/hocbf-sim" sweep "$studies/$n.yaml" -o "$out/$n" "$@" || sweep_status=$?
  if [ ! -f "$out/$n/sweep.csv" ]; then
    echo "study.sh: $n: the sweep wrote no sweep.csv (exit $sweep_status)" >&2
    exit 1
  fi
  [ "$sweep_status" -eq 0 ] || status=1
  "$python" "$root/scripts/study_report.py" "$out/$n/sweep.csv" --sweep "$studies/$n.yaml" \
    --title "$n ($studies/$n.yaml)" | tee "$out/$n/report.txt" || status=1
  echo
done
exit $status
