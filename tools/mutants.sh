#!/usr/bin/env bash
# Mutation testing of the core modules with cargo-mutants (not part of CI:
# it takes hours). Each surviving mutant is a line the tests do not check.
#   tools/mutants.sh                 # every core file
#   tools/mutants.sh --shard 0/8     # the first eighth (consecutive: slice sharding)
#   tools/mutants.sh --shard 0/24 --sharding round-robin   # a sample across all files
#   FILES="src/sim/engine/motion.rs" tools/mutants.sh
# Results land in mutants.out/ (outcomes.json, missed.txt, caught.txt).
# On a 2-core machine one mutant costs 35–60 s; the whole set runs for hours.
# Needs `cargo install cargo-mutants`.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v cargo-mutants >/dev/null || { echo "cargo install cargo-mutants first" >&2; exit 2; }
FILES=${FILES:-"src/model/**/*.rs src/blocking/*.rs src/sim/engine/motion.rs src/sim/engine/entry.rs"}
args=()
for f in $FILES; do args+=(-f "$f"); done
# The generated coefficient tables are data, pinned by the hand-worked
# checks in model::wind; mutating each digit of them says nothing new.
exec cargo mutants "${args[@]}" -e src/model/wind/tables.rs \
  --profile release --jobs "${JOBS:-1}" --minimum-test-timeout 60 "$@"
