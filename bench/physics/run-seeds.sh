#!/usr/bin/env bash
# A problem over seeds in the kinematic simulator and in MuJoCo, one `planner run` per seed and
# robot, one at a time: goals reached, simulated and wall seconds (their ratio is the cost
# figure of docs/results.md), and how many runs ended on each first stalled action.
#
#   eval "$(bash ci/install-mujoco.sh)" && cargo build --release --features mujoco
#   bash bench/physics/run-seeds.sh domains/kitchen/heat_croissant.pddl 20
set -euo pipefail
cd "$(dirname "$0")/../.."
planner=${PLANNER:-target/release/planner}
problem=${1:-domains/kitchen/heat_croissant.pddl}
runs=${2:-20}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for robot in sim mujoco; do
  start=$(date +%s.%N)
  for seed in $(seq 1 "$runs"); do
    "$planner" run "$problem" --robot "$robot" --seed "$seed" --json > "$out/$robot-$seed.json" || true
  done
  end=$(date +%s.%N)
  python3 - "$out" "$robot" "$runs" "$start" "$end" "$problem" <<'PY'
import collections, json, sys
out, robot, runs, start, end, problem = sys.argv[1], sys.argv[2], int(sys.argv[3]), *map(float, sys.argv[4:6]), sys.argv[6]
reports = [json.load(open(f"{out}/{robot}-{seed}.json")) for seed in range(1, runs + 1)]
reached = sum(r["goal_reached"] for r in reports)
sim = sum(r["sim_time"] for r in reports)
wall = end - start
stalls = collections.Counter()
for r in reports:
    first = next((a for a in r["actions"] if a.get("outcome") not in ("done", None)), None)
    if not r["goal_reached"]:
        stalls[first["name"] if first else r["end_reason"]] += 1
print(f"{problem} --robot {robot}: {reached}/{runs} reached the goal; {sim:.1f} s simulated in "
      f"{wall:.1f} s wall ({sim / wall:.1f} simulated s per wall s)")
for step, n in stalls.most_common():
    print(f"  failed runs whose first unfinished action was {step}: {n}")
PY
done
