#!/usr/bin/env bash
# Mutation testing with cargo-mutants (not part of CI: it takes hours). Each
# surviving mutant is a line the tests do not check.
#
#   tools/mutants.sh                       # the core: model, blocking, the engine's moves
#   AREA=measure tools/mutants.sh          # sim/measure
#   AREA=observe tools/mutants.sh          # observe
#   AREA=geometry tools/mutants.sh         # geometry
#   AREA=report tools/mutants.sh           # report
#   FILES="src/sim/engine/kinematic.rs" tools/mutants.sh
#   AREA=observe tools/mutants.sh --list   # the mutants, without testing them
#   AREA=report tools/mutants.sh --shard 0/4 --sharding round-robin
#
# Each area runs in three passes, the later ones only on what the earlier
# left alive (by name), so that most mutants cost one short build:
#   1. the unit tests (`cargo test --lib`): one build of the library in
#      test mode, and a few seconds of tests;
#   2. the unit and integration tests (`--tests`), on what pass 1 left;
#   3. the doc tests (`--doc`), which pin several hand-worked values, on
#      what pass 2 left.
# Passes 2 and 3 test only the mutants the pass before left alive, skip
# the unmutated baseline (pass 1 has built and passed the tree) and give
# each mutant TIMEOUT seconds (default 900).
# A sample of an area (every Nth mutant) estimates its missed share;
# --in-place mutates the tree itself (use a worktree of its own), so that
# the build is incremental instead of a copy built from scratch each pass:
#   AREA=observe tools/mutants.sh --in-place --shard 0/40 --sharding round-robin
# What survives all three is missed; outcomes are in mutants.out/ (or the
# folder given with -o): outcomes.json, missed.txt, caught.txt.
#
# Speed: the `mutants` profile (Cargo.toml) builds at opt-level 1 with
# incremental compilation and no debug info: a mutant's build is what
# costs, and the unit tests do not need the full optimisation. Needs
# `cargo install cargo-mutants --locked`.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v cargo-mutants >/dev/null || { echo "cargo install cargo-mutants first" >&2; exit 2; }

AREA=${AREA:-core}
# Mutations that say nothing new, each excluded for a reason:
# - the generated coefficient tables are data, pinned by the hand-worked
#   checks in model::wind;
# - a function returning a tuple of six integers gets 3^6 replacement
#   mutants; its test pins the whole tuple, so one is as good as all;
# - the plots' layout (margins, font sizes, label areas, colours) is
#   styling, looked at, not computed;
# - a function returning two byte vectors (a plot's SVG and PNG) gets 18
#   replacements; the empty pair is kept, the ones of a single 0 or 1 byte
#   are no different to a test that decodes the picture.
excludes=(-e src/model/wind/tables.rs)
exclude_re=()
case "$AREA" in
  core)
    files="src/model/**/*.rs src/blocking/*.rs src/sim/engine/kinematic.rs src/sim/engine/steered.rs src/sim/engine/entry.rs"
    ;;
  measure)
    files="src/sim/measure/*.rs"
    ;;
  observe)
    files="src/observe/*.rs"
    exclude_re+=(-E 'replace civil -> \(\(i64, i64, i64\), \(i64, i64, i64\)\) with')
    ;;
  geometry)
    files="src/geometry/*.rs"
    ;;
  report)
    files="src/report/*.rs"
    exclude_re+=(-E 'src/report/plots.rs.*(margin|label_area_size|font|stroke_width|caption|RGBColor)'
      -E 'with PlotResult::.*vec!\[[01]\]' -E 'with PlotResult::(from_iter|from)\(')
    ;;
  *) echo "AREA must be core, measure, observe, geometry or report" >&2; exit 2 ;;
esac
files=${FILES:-$files}
set -f
args=()
for f in $files; do args+=(-f "$f"); done
set +f
common=("${args[@]}" "${excludes[@]}" "${exclude_re[@]}" --profile mutants
  --minimum-test-timeout 60)
# Parallel build folders (JOBS=2) only when not mutating in place.
[[ -n "${JOBS:-}" ]] && common+=(--jobs "$JOBS")

all=("$@")
for a in "$@"; do
  if [[ "$a" == "--list" ]]; then
    exec cargo mutants "${common[@]}" "$@"
  fi
done

# The later passes test exactly what the pass before left alive, named one
# by one (`--re`), and take neither --shard nor --sharding: sharding the
# remaining list again would pick other mutants. (cargo-mutants 27.1 lets
# its "delete field" mutants through `--re`: a later pass may test a few
# more than were left.)
out=.
rest=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    -o|--output) out=$2; rest+=("$1" "$2"); shift 2 ;;
    --shard|--sharding) shift 2 ;;
    *) rest+=("$1"); shift ;;
  esac
done
survivors() {
  local re=()
  while IFS= read -r name; do
    [[ -n "$name" ]] && re+=(--re "^$(printf '%s' "$name" | sed 's/[][\.*^$(){}?+|]/\\&/g')\$")
  done < <(cat "$out/mutants.out/missed.txt" "$out/mutants.out/timeout.txt" 2>/dev/null)
  [[ ${#re[@]} -eq 0 ]] || printf '%s\0' "${re[@]}"
}
later=(--baseline skip --timeout "${TIMEOUT:-900}")
echo "== pass 1: the unit tests"
cargo mutants "${common[@]}" "${all[@]}" -- --lib || true
for pass in "2: unit and integration tests|--tests" "3: the doc tests|--doc"; do
  mapfile -d '' re < <(survivors)
  if [[ ${#re[@]} -eq 0 ]]; then
    echo "== nothing left alive"
    break
  fi
  echo "== pass ${pass%%|*}, on the $(( ${#re[@]} / 2 )) left alive"
  cargo mutants "${common[@]}" "${later[@]}" "${rest[@]}" "${re[@]}" -- "${pass##*|}" || true
done
