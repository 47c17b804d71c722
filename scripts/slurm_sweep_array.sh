#!/bin/bash
# One shard of a sweep a task:  sbatch [--array=0-(N-1)] slurm_sweep_array.sh SWEEP.yaml [OUT_DIR]
# Task I of N runs --shard I/N into OUT_DIR/I (default OUT_DIR: shards); hocbf-sim must be on PATH.
#SBATCH --job-name=hocbf-sweep
#SBATCH --array=0-7
#SBATCH --cpus-per-task=4
set -euo pipefail
sweep="${1:?usage: sbatch [--array=0-(N-1)] slurm_sweep_array.sh SWEEP.yaml [OUT_DIR]}"
out="${2:-shards}"
: "${SLURM_ARRAY_TASK_ID:?not a Slurm job array task (submit this script with sbatch)}"
# The task ids are the shard indices: the array must be 0..N-1.
if [ "$SLURM_ARRAY_TASK_MIN" -ne 0 ] || [ "$SLURM_ARRAY_TASK_MAX" -ne $((SLURM_ARRAY_TASK_COUNT - 1)) ]; then
  echo "slurm_sweep_array.sh: --array must be 0-$((SLURM_ARRAY_TASK_COUNT - 1)), got ids $SLURM_ARRAY_TASK_MIN..$SLURM_ARRAY_TASK_MAX" >&2
  exit 2
fi
hocbf-sim sweep "$sweep" -j "$SLURM_CPUS_PER_TASK" \
  --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" -o "$out/$SLURM_ARRAY_TASK_ID"
