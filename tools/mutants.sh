#!/usr/bin/env bash
# Mutation testing of the core modules with cargo-mutants (not part of CI:
# it takes hours). Each surviving mutant is a line the tests do not check.
#   tools/mutants.sh                 # every core file
#   tools/mutants.sh --shard 0/8     # the first eighth (consecutive: slice sharding)
#   tools/mutants.sh --shard 0/24 --sharding round-robin   # a sample across all files
#   FILES="src/sim/engine/motion.rs" tools/mutants.sh
#   tools/mutants.sh --list          # the mutants, without testing them
# Results land in mutants.out/ (outcomes.json, missed.txt, caught.txt), or in
# the folder given with -o.
#
# Speed: the `mutants` profile (Cargo.toml) is the release build without
# debug info and with incremental compilation, so a one-line mutant rebuilds
# in about 5 s instead of 30 s; nextest runs the unit and integration tests
# and stops at the first failure, so a caught mutant costs a few seconds and
# a missed one the whole suite, about 45 s (34 s of it one test, the
# closed-loop check of the observed-area ("hole") estimator). Doc tests are
# not run (nextest does not run them; each compiles on its own and they
# cost 30 s a mutant), so a mutant only a doc test would catch counts as
# missed. On a 2-core machine one mutant costs 10–50 s: 63 mutants of
# `motion.rs` took 28 min.
# Needs `cargo install cargo-mutants cargo-nextest --locked`.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v cargo-mutants >/dev/null || { echo "cargo install cargo-mutants first" >&2; exit 2; }
command -v cargo-nextest >/dev/null || { echo "cargo install cargo-nextest first" >&2; exit 2; }
# The globs go to cargo-mutants as they are (it matches `**` itself).
FILES=${FILES:-"src/model/**/*.rs src/blocking/*.rs src/sim/engine/motion.rs src/sim/engine/entry.rs"}
set -f
args=()
for f in $FILES; do args+=(-f "$f"); done
set +f
# The generated coefficient tables are data, pinned by the hand-worked
# checks in model::wind; mutating each digit of them says nothing new.
exec cargo mutants "${args[@]}" -e src/model/wind/tables.rs \
  --profile mutants --test-tool nextest --jobs "${JOBS:-1}" \
  --minimum-test-timeout 30 "$@"
