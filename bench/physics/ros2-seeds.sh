#!/usr/bin/env bash
# Heat croissant through the ROS 2 interface against the MuJoCo world: per seed, `planner sim
# serve --robot mujoco --lockstep` serves the kitchen (what the gripper holds on /gripper/held,
# from its fingers' own signals) and `planner run --robot ros2` drives it over DDS, in a private
# network namespace (DDS discovery multicasts; root: unshare -n). Prints goals reached and the
# failed seeds' end reasons.
#
#   eval "$(bash ci/install-mujoco.sh)" && cargo build --release --features mujoco
#   bash bench/physics/ros2-seeds.sh 100
set -euo pipefail
cd "$(dirname "$0")/../.."
planner=${PLANNER:-target/release/planner}
runs=${1:-20}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cat > "$out/robot.yaml" <<'YAML'
# The kitchen's default topics, with what the gripper holds published and no button topic.
lost_timeout: 5
max_pose_age: 1
held: /gripper/held
attributes:
  button: {pressed: none}
YAML
export planner out runs
unshare -n sh -c '
ip link set lo up && ip link set lo multicast on && ip route add 224.0.0.0/4 dev lo
for seed in $(seq 1 "$runs"); do
  "$planner" sim serve domains/kitchen/scene.yaml --robot mujoco --lockstep --seed "$seed" \
    --robot-config "$out/robot.yaml" 2>"$out/serve-$seed.err" &
  server=$!
  timeout 300 "$planner" run domains/kitchen/heat_croissant.pddl --robot ros2 --seed "$seed" \
    --robot-config "$out/robot.yaml" --json >"$out/run-$seed.json" 2>"$out/run-$seed.err" || true
  kill "$server" 2>/dev/null || true
  wait "$server" 2>/dev/null || true
done'
python3 - "$out" "$runs" <<'PY'
import json, sys
out, runs = sys.argv[1], int(sys.argv[2])
reached, failed = 0, []
for seed in range(1, runs + 1):
    try:
        report = json.load(open(f"{out}/run-{seed}.json"))
    except (OSError, ValueError):
        failed.append((seed, open(f"{out}/run-{seed}.err").read().strip().splitlines()[-1:]))
        continue
    if report["goal_reached"]:
        reached += 1
    else:
        failed.append((seed, report["end_reason"]))
print(f"heat_croissant over ROS 2 against MuJoCo: {reached}/{runs} reached the goal")
for seed, why in failed:
    print(f"  seed {seed}: {why}")
PY
