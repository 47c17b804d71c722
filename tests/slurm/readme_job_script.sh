#!/usr/bin/env bash
# Checks that the README's Slurm job script (its ```sh block that starts with #!/bin/bash and has
# an #SBATCH --array line) is, byte for byte, scripts/slurm_sweep_array.sh, the file that
# scripts/slurm_local.sh runs on a real Slurm.
#   tests/slurm/readme_job_script.sh README.md scripts/slurm_sweep_array.sh
set -euo pipefail
readme="$1"
script="$2"
block="$(mktemp)"
trap 'rm -f "$block"' EXIT
awk '
  /^```sh$/ { inside = 1; text = ""; next }
  /^```$/ && inside {
    if (text ~ /^#!\/bin\/bash\n/ && text ~ /\n#SBATCH --array=/) { printf "%s", text; found = 1; exit }
    inside = 0; next
  }
  inside { text = text $0 "\n" }
  END { exit found ? 0 : 1 }
' "$readme" >"$block" || { echo "$readme: no \`\`\`sh block with #!/bin/bash and #SBATCH --array" >&2; exit 1; }
if ! cmp -s "$block" "$script"; then
  echo "$readme: the Slurm job script differs from $script (keep them identical):" >&2
  diff "$block" "$script" >&2 || true
  exit 1
fi
echo "README job script == $script"
