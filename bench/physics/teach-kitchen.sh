#!/usr/bin/env bash
# The kitchen taught in MuJoCo: a copy of domains/kitchen whose demonstrations are all recorded
# by `planner demo --robot mujoco` (the same teacher, seeds and counts as
# domains/regenerate-demos.sh), so its skills learn what a gripper that holds by friction
# observes. One change to the teaching: the press is taught with the gripper closed (the shipped
# teach.yaml presses with it open, as the kinematic point hand can; the physical pads, 11 cm
# apart, straddle the 6 cm cap, so every open-handed press is discarded in MuJoCo).
#
#   eval "$(bash ci/install-mujoco.sh)" && cargo install --path . --features mujoco
#   bash bench/physics/teach-kitchen.sh /tmp/kitchen-mujoco
#   bash bench/physics/run-seeds.sh /tmp/kitchen-mujoco/heat_croissant.pddl 100
set -euo pipefail
cd "$(dirname "$0")/../.."
# The planner on PATH (`cargo install --path . --features mujoco`), else the release build.
planner=${PLANNER:-$(command -v planner || echo target/release/planner)}
out=${1:?usage: teach-kitchen.sh DIR}
if [ -e "$out" ]; then
  echo "teach-kitchen.sh: $out exists; give a new folder" >&2
  exit 2
fi
cp -r domains/kitchen "$out"
rm -rf "$out/.cache"
find "$out/demos" -name '*.mcap' -delete
sed -i 's/gripper: open/gripper: closed/' "$out/demos/press/teach.yaml"
k=domains/kitchen
demo() { "$planner" demo "$@" --robot mujoco; }
demo press --domain "$out" -n 4 --seed 1
demo press --domain "$out" --scene $k/mirrored.scene.yaml -n 4 --seed 1 --first-index 4
demo grasp --scene $k/scene.yaml -n 4 --seed 2 -o "$out/demos/grasp"
demo grasp --scene $k/mirrored.scene.yaml -n 4 --seed 2 --first-index 4 -o "$out/demos/grasp"
demo grasp-from-dish --scene $k/warm.scene.yaml -n 2 --seed 6 --first-index 8 -o "$out/demos/grasp"
demo grasp-from-dish --scene $k/hot.scene.yaml -n 2 --seed 5 --first-index 10 -o "$out/demos/grasp"
demo release --scene $k/scene.yaml -n 4 --seed 3 -o "$out/demos/release"
demo release --scene $k/mirrored.scene.yaml -n 4 --seed 3 --first-index 4 -o "$out/demos/release"
demo fetch --domain "$out" -n 12 --seed 1
demo set-on --domain "$out" -n 24 --seed 1
