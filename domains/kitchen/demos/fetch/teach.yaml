# How `planner demo fetch --domain domains/kitchen` teaches taking a container that stands on no
# stove by its handle (3 cm beyond its rim, towards the robot, at rim height; sim::HANDLE_REACH):
# from a random pose above the kitchen, over the handle, down onto it, close, lift. The variants
# put the pan or the dish where `--perturb random` can leave a container: in front of the stove
# row, right of it, or behind it.
reference: pan
# `target` records the handle, where the hand closes (skills.yaml measures to it as well).
reference_point: handle
effect: fetched
setup:
  - put: { object: pan, at: [[0.38, 0.45], [-0.10, 0.45]] }
  - start: random
aim: 0.003
moves:
  - to: [0, 0, [0.08, 0.12]]
    from: handle
    jitter: 0.01
    gripper: open
  - to: [0, 0, 0]
    from: handle
  - dwell: [0.3, 0.45]
    gripper: closed
  - to: [0, 0, [0.10, 0.14]]
    from: handle
expect: { holding: pan }
variants:
  - {}
  - reference: dish
    setup: [ { put: { object: dish, at: [[0.38, 0.45], [-0.10, 0.45]] } }, { start: random } ]
    expect: { holding: dish }
  - setup: [ { put: { object: pan, at: [[0.40, 0.90], [-0.75, -0.50]] } }, { start: random } ]
  - reference: dish
    setup: [ { put: { object: dish, at: [[0.86, 0.94], [-0.50, -0.05]] } }, { start: random } ]
    expect: { holding: dish }
