#!/usr/bin/env bash
# The neighbour-rule ablation of issue 26: each experiment under --fallback default, paper (the
# paper's ±1-bin mean) and none, 20 runs a row. Prints one Markdown row per experiment and rule:
# runs reaching the goal, mean and most replans, each action's first-try success, and per skill
# the share of visited configurations the networks saw. Usage: bash
# bench/skills/fallback_ablation.sh [RULE...] (after `cargo build --release`); ABLATION_ARGS adds
# flags to every experiment.
set -euo pipefail
cd "$(dirname "$0")/../.."
planner=${PLANNER:-target/release/planner}
rules=("$@")
[ ${#rules[@]} -gt 0 ] || rules=(default paper none)
experiments=(
  "heat-croissant --runs 20"
  "heat-croissant --runs 20 --seed 1000"
  "domains/kitchen/mirrored.pddl --runs 20"
  "kitchen-layouts --layouts 20 --runs 1 --seed 1"
  "maze1 --runs 20 --seed 1"
  "maze2 --runs 20 --seed 1"
)
for rule in "${rules[@]}"; do
  for experiment in "${experiments[@]}"; do
    # shellcheck disable=SC2086 # the experiment and ABLATION_ARGS are lists of flags
    "$planner" experiment $experiment --fallback "$rule" ${ABLATION_ARGS:-} --json \
      | python3 -c '
import json, sys
rule, experiment = sys.argv[1], sys.argv[2]
summaries = json.load(sys.stdin)
runs = sum(s["runs"] for s in summaries)
goals = sum(s["successes"] for s in summaries)
replans = sum(s["mean_replans"] * s["runs"] for s in summaries) / max(runs, 1)
most = max(s["max_replans"] for s in summaries)
tries, coverage = {}, {}
for s in summaries:
    for t in s["first_tries"]:
        a = tries.setdefault(t["action"], [0, 0]); a[0] += t["done"]; a[1] += t["tries"]
    for c in s["coverage"]:
        a = coverage.setdefault(c["skill"], [0, 0, 0, 0])
        for k, key in enumerate(["seen_inferences", "inferences", "seen_configurations", "configurations"]):
            a[k] += c[key]
first = ", ".join(f"{a} {d}/{n}" for a, (d, n) in sorted(tries.items()))
seen = ", ".join(f"{k} {100*a[0]/max(a[1],1):.0f}% / {100*a[2]/max(a[3],1):.0f}%" for k, a in sorted(coverage.items()))
print(f"| {experiment} | {rule} | {goals}/{runs} | {replans:.2f} (max {most}) | {first} | {seen} |")
' "$rule" "$experiment" || true
  done
done
