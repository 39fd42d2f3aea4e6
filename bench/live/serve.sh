#!/usr/bin/env bash
# The served simulator's loop with the live view: `planner sim serve` driven by `planner run
# --robot ros2` (the kitchen, heat_croissant.pddl), without --live and with --live and the
# Python viewer the tests use (tests/support/live_viewer.py) subscribed to every channel.
#
# - real time: `sim serve --max-time 30` steps every 20 ms of wall time; its wall time says
#   whether it kept its period (30 s for 1500 steps);
# - lockstep: `sim serve --lockstep` steps once per twist; the run's wall time over the steps
#   served is the time a served step takes, the controller's own work included.
#
# DDS multicasts, so everything runs in a private network namespace (root, `unshare -n`), as the
# tests do. Usage: bench/live/serve.sh [REPEATS]   (from anywhere; dev profile, as the tests build)
set -euo pipefail
cd "$(dirname "$0")/../.."
repeats=${1:-2}
if [ "${PLANNER_SERVE_BENCH_INSIDE:-}" != 1 ]; then
  venv=target/live-viewer-venv
  if ! "$venv/bin/python" -c 'import websockets' 2>/dev/null; then
    python3 -m venv "$venv"
    "$venv/bin/python" -m pip install --quiet 'websockets==15.0.1'
  fi
  cargo build --bin planner --locked --quiet
  PLANNER_SERVE_BENCH_INSIDE=1 exec unshare -n "$0" "$@"
fi
ip link set lo up && ip link set lo multicast on && ip route add 224.0.0.0/4 dev lo
planner=target/debug/planner
python=target/live-viewer-venv/bin/python
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The robot.yaml of tests/all/ros2_robot.rs: patient under load, no `pressed` topic.
printf 'lost_timeout: 5\nmax_pose_age: 1\nattributes:\n  button: {pressed: none}\n' > "$work/robot.yaml"

# serve MODE PACING ARGS...: starts `sim serve` (and, for MODE live, the viewer), runs the kitchen
# against it, waits for both; prints one line.
serve() {
  local mode=$1 pacing=$2
  shift 2
  local live=() start end
  [ "$mode" = live ] && live=(--live 127.0.0.1:0)
  rm -f "$work/serve.err"
  start=$(date +%s.%N)
  "$planner" sim serve domains/kitchen/scene.yaml --robot-config "$work/robot.yaml" "$@" \
    "${live[@]}" 2> "$work/serve.err" &
  local server=$! viewer=
  if [ "$mode" = live ]; then
    until grep -qs 'live view on' "$work/serve.err"; do sleep 0.02; done
    "$python" tests/support/live_viewer.py "$(grep -o 'ws://[0-9.:]*' "$work/serve.err")" \
      "$work/seen.json" &
    viewer=$!
  fi
  local run_start run_end
  run_start=$(date +%s.%N)
  "$planner" run domains/kitchen/heat_croissant.pddl --robot ros2 \
    --robot-config "$work/robot.yaml" --json > "$work/run.json" 2> "$work/run.err" || true
  run_end=$(date +%s.%N)
  [ "$pacing" = lockstep ] && kill -INT "$server"
  # Real time: the run ends first, and the server at its --max-time.
  wait "$server" || true
  end=$(date +%s.%N)
  [ -n "$viewer" ] && wait "$viewer"
  python3 - "$mode" "$pacing" "$start" "$end" "$run_start" "$run_end" "$work" <<'EOF'
import json, re, sys
mode, pacing, start, end, run_start, run_end, work = sys.argv[1:]
served = open(f"{work}/serve.err").read()
steps = int(re.search(r"served (\d+) steps", served).group(1))
goal = json.load(open(f"{work}/run.json"))["goal_reached"]
line = f"{pacing:9} {mode:5} goal {goal}, served {steps} steps"
if pacing == "lockstep":
    run = float(run_end) - float(run_start)
    line += f", run {run:.2f} s wall, {1e3 * run / steps:.2f} ms a served step"
else:
    line += f" in {float(end) - float(start):.2f} s wall"
if mode == "live":
    seen = len(json.load(open(f"{work}/seen.json"))["messages"])
    dropped = re.search(r"(\d+) of (\d+) messages dropped", served)
    line += f", viewer saw {seen} messages, {dropped.group(0) if dropped else 'none dropped'}"
print(line)
EOF
}

for _ in $(seq "$repeats"); do
  for mode in plain live; do serve "$mode" realtime --max-time 30; done
  for mode in plain live; do serve "$mode" lockstep --lockstep; done
done
