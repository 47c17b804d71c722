#!/usr/bin/env bash
# Checks that the README's ```yaml block whose first line is FILE's first line is, byte for
# byte, FILE (so the scenario the README shows is the one the tests run).
#   tests/config/readme_yaml_block.sh README.md configs/examples/expression/unicycle.yaml
set -euo pipefail
readme="$1"
file="$2"
first="$(head -n 1 "$file")"
block="$(mktemp)"
trap 'rm -f "$block"' EXIT
awk -v first="$first" '
  /^```yaml$/ { inside = 1; text = ""; lines = 0; next }
  /^```$/ && inside {
    if (head == first) { printf "%s", text; found = 1; exit }
    inside = 0; next
  }
  inside { if (lines == 0) head = $0; lines++; text = text $0 "\n" }
  END { exit found ? 0 : 1 }
' "$readme" >"$block" || { echo "$readme: no \`\`\`yaml block starting with: $first" >&2; exit 1; }
if ! cmp -s "$block" "$file"; then
  echo "$readme: the yaml block differs from $file (keep them identical):" >&2
  diff "$block" "$file" >&2 || true
  exit 1
fi
echo "README block == $file"
