#!/usr/bin/env bash
# Regenerates every shipped demonstration, byte for byte, with the scripted teacher of the `sim`
# crate. Each line below is one `planner demo` call (sim/tests/all/shipped_demos.rs reads these lines
# and checks that the library reproduces the files). Run from anywhere: ./domains/regenerate-demos.sh
set -euo pipefail
cd "$(dirname "$0")/.."
demo() { cargo run --quiet --release -- demo "$@"; }

# Kitchen (experiments 2 and 3): press the button, grasp from the dish and the pan, release into
# the pan and the dish; each also in the kitchen mirrored left to right, so that the release has
# carried food in both directions (kitchens with the pan left of the dish, issue 11) and the
# grasp and the press have reached their object from either side (issue 26).
demo press --domain domains/kitchen -n 4 --seed 1
demo press --domain domains/kitchen --scene domains/kitchen/mirrored.scene.yaml -n 4 --seed 1 --first-index 4
demo grasp --scene domains/kitchen/scene.yaml -n 4 --seed 2 -o domains/kitchen/demos/grasp
demo grasp --scene domains/kitchen/mirrored.scene.yaml -n 4 --seed 2 --first-index 4 -o domains/kitchen/demos/grasp
# The grasp from the dish also of warm and hot food, which `pick` needs for food knocked out
# during or after heating (issue 26).
demo grasp-from-dish --scene domains/kitchen/warm.scene.yaml -n 2 --seed 6 --first-index 8 -o domains/kitchen/demos/grasp
demo grasp-from-dish --scene domains/kitchen/hot.scene.yaml -n 2 --seed 5 --first-index 10 -o domains/kitchen/demos/grasp
demo release --scene domains/kitchen/scene.yaml -n 4 --seed 3 -o domains/kitchen/demos/release
demo release --scene domains/kitchen/mirrored.scene.yaml -n 4 --seed 3 --first-index 4 -o domains/kitchen/demos/release
demo fetch --domain domains/kitchen -n 12 --seed 1
demo set-on --domain domains/kitchen -n 24 --seed 1

# Mazes (experiment 1): one-cell pushes and the four sets, in the teaching scene (the maze grid
# with both mazes' objects): each skill shown 8 times, alternately with the cylinder and the
# cake, in cells drawn at random.
demo push-left --scene domains/maze/teach.scene.yaml -n 8 --seed 10 -o domains/maze/demos/push-left
demo push-right --scene domains/maze/teach.scene.yaml -n 8 --seed 11 -o domains/maze/demos/push-right
demo push-far --scene domains/maze/teach.scene.yaml -n 8 --seed 12 -o domains/maze/demos/push-far
demo push-close --scene domains/maze/teach.scene.yaml -n 8 --seed 13 -o domains/maze/demos/push-close
demo set-left --scene domains/maze/teach.scene.yaml -n 16 --seed 20 -o domains/maze/demos/set-left
demo set-right --scene domains/maze/teach.scene.yaml -n 16 --seed 21 -o domains/maze/demos/set-right
demo set-front --scene domains/maze/teach.scene.yaml -n 16 --seed 22 -o domains/maze/demos/set-front
demo set-back --scene domains/maze/teach.scene.yaml -n 16 --seed 23 -o domains/maze/demos/set-back
