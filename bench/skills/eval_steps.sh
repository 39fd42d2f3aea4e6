#!/usr/bin/env bash
# Every shipped skill evaluated in the world it runs in: `planner skill eval-step` on one step of
# each bound action, 100 attempts each, for the seeds given (default 0 and 4242). Steps that need
# a held object or a moved one run their plan's earlier steps first (`--after`). Prints one line
# per step. Usage: bash bench/skills/eval_steps.sh [SEED...] (after `cargo build --release`);
# EVAL_ARGS adds flags to every evaluation (EVAL_ARGS="--execution paper" for the ablation);
# KITCHEN_ONLY=1 evaluates the heat-croissant steps alone, in KITCHEN (default
# heat_croissant.pddl; domains/kitchen/mirrored.pddl for the other side; its folder's
# pan_knocked_off.pddl, or KNOCKED, for fetch and set-on).
set -euo pipefail
cd "$(dirname "$0")/../.."
planner=${PLANNER:-target/release/planner}
kitchen=${KITCHEN:-domains/kitchen/heat_croissant.pddl}
knocked=${KNOCKED:-$(dirname "$kitchen")/pan_knocked_off.pddl}
maze1=domains/maze/maze1.pddl
maze2=domains/maze/maze2.pddl
seeds=("$@")
[ ${#seeds[@]} -gt 0 ] || seeds=(0 4242)
for seed in "${seeds[@]}"; do
  echo "# seed $seed"
  # shellcheck disable=SC2086 # EVAL_ARGS is a list of flags
  # A step whose setup never succeeds (e.g. with --no-fallback) prints its error and the script
  # goes on with the next.
  eval_step() {
    "$planner" skill eval-step "$@" --starts 100 --seed "$seed" ${EVAL_ARGS:-} \
      || echo "$2: no figure (exit $?)"
  }
  eval_step $kitchen "(press-on button stove4)"
  eval_step $kitchen "(grasp croissant dish)"
  before=(--after "(press-on button stove4)" --after "(grasp croissant dish)")
  eval_step $kitchen "(release croissant pan stove4)" "${before[@]}"
  before+=(--after "(release croissant pan stove4)" --after "(heat croissant pan stove4)")
  eval_step $kitchen "(grasp croissant pan)" "${before[@]}"
  before+=(--after "(grasp croissant pan)")
  eval_step $kitchen "(release croissant dish stove1)" "${before[@]}"
  before+=(--after "(release croissant dish stove1)")
  eval_step $kitchen "(press-off button stove4)" "${before[@]}"
  [ -z "${KITCHEN_ONLY:-}" ] || continue
  eval_step $knocked "(fetch pan)"
  eval_step $knocked "(set-on pan stove4)" --after "(fetch pan)"
  for side in front left right back; do
    eval_step $maze1 "(set-$side cylinder)"
  done
  eval_step $maze1 "(push-far cylinder c0_4 c1_4)"
  eval_step $maze1 "(push-left cylinder c0_4 c0_5)"
  eval_step $maze2 "(push-right cake c0_4 c0_3)"
  eval_step $maze1 "(push-close cylinder c2_4 c1_4)" --after "(set-front cylinder)" \
    --after "(push-far cylinder c0_4 c1_4)" --after "(push-far cylinder c1_4 c2_4)" \
    --after "(set-back cylinder)"
done
