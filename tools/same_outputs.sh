#!/usr/bin/env bash
# Checks that two builds give the same outputs: every shipped scenario is
# run (or swept, if it has a [sweep] table) with each binary, and the
# folders are compared byte for byte, except the two values that are not
# reproducible: `wall_s` in summary.json and the git revision in
# manifest.json.
#   tools/same_outputs.sh OLD_BINARY NEW_BINARY [SCENARIO.toml ...]
set -euo pipefail
[[ $# -ge 2 ]] || { echo "usage: $0 OLD_BINARY NEW_BINARY [SCENARIO.toml ...]" >&2; exit 2; }
old=$(realpath "$1"); new=$(realpath "$2"); shift 2
cd "$(dirname "$0")/.."
scenarios=("$@")
[[ ${#scenarios[@]} -gt 0 ]] || scenarios=(scenarios/*.toml)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
for scenario in "${scenarios[@]}"; do
  name=$(basename "$scenario" .toml)
  for side in old new; do
    bin=$old; [[ $side == new ]] && bin=$new
    if grep -q '^\[sweep' "$scenario"; then
      "$bin" sweep "$scenario" --out "$work/$side/$name" --allow-long >/dev/null 2>&1
    else
      "$bin" run "$scenario" --out "$work/$side/$name" --replay --allow-long >/dev/null 2>&1 || [[ $? -eq 3 ]]
    fi
    # The values that differ between any two runs.
    find "$work/$side/$name" -name summary.json -exec sed -i -E 's/"wall_s": [0-9.e+-]+/"wall_s": 0/' {} +
    find "$work/$side/$name" -name manifest.json -exec sed -i -E 's/"git_revision": "[^"]*"/"git_revision": ""/' {} +
  done
  if diff -r "$work/old/$name" "$work/new/$name" >/dev/null; then
    echo "same       $scenario ($(find "$work/new/$name" -type f | wc -l) files)"
  else
    echo "DIFFERENT  $scenario:"
    diff -rq "$work/old/$name" "$work/new/$name" | sed 's/^/  /' || true
    status=1
  fi
done
exit $status
