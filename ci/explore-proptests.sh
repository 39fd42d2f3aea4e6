#!/usr/bin/env bash
# Explores the property tests with fresh random seeds. CI and `cargo test` use the fixed seed in
# .cargo/config.toml, so that every clone gets the same answer; this script draws a new seed per
# round (ROUNDS rounds, default 20) and runs every property test with it, ROUNDS times as many
# cases in all. A failure prints its seed (rerun with PROPTEST_RNG_SEED=<seed> cargo test ...), and
# proptest appends the shrunk case to the test's `.proptest-regressions` file: commit that line
# with the fix, so that CI replays the case before any new ones.
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-20}
# Every test module that holds a `proptest!` block, as `package:binary:module`: each crate's
# integration tests are one binary, `tests/all/main.rs`, with a module per file.
targets=$(grep -l 'proptest!' */tests/all/*.rs tests/all/*.rs 2>/dev/null \
  | sed -E 's#^tests/all/([^/]+)\.rs$#planner-cli:all:\1#; s#^([^/]+)/tests/all/([^/]+)\.rs$#\1:all:\2#')
packages=()
for t in $targets; do packages+=(-p "${t%%:*}"); done
cargo test --locked --quiet --no-run "${packages[@]}" --test all
failed=0
for round in $(seq "$rounds"); do
  seed=$(od -An -N8 -tu8 /dev/urandom | tr -d ' ')
  for t in $targets; do
    module=${t##*:}
    if ! PROPTEST_RNG_SEED=$seed cargo test --locked --quiet -p "${t%%:*}" --test all -- \
      "$module::" > /tmp/explore-proptests.$$ 2>&1; then
      echo "round $round: $module FAILED with PROPTEST_RNG_SEED=$seed"
      grep -E 'minimal failing input|panicked' /tmp/explore-proptests.$$ | head -5
      failed=1
    fi
  done
  echo "round $round/$rounds (seed $seed) done"
done
rm -f /tmp/explore-proptests.$$
exit $failed
