# How `planner demo set-on --domain domains/kitchen` teaches setting a carried container down on
# a stove: the container taken by its handle where it stood (off the stoves) and lifted, as
# `fetch` leaves it; then over the stove, its base 5-8 cm above the stove's top, down until it
# is 1.2 cm above it, open (it drops onto the stove), and up. `from: held_base` measures the
# points for the carried container's base, so one file serves the pan and the dish. The grip is
# up to 1.5 cm off the handle, as `fetch` closes it within the gripper's tolerance.
reference: stove4
effect: set-down
setup:
  - put: { object: pan, at: [[0.38, 0.45], [-0.10, 0.45]] }
  - hold: { object: pan, off: &grip [[-0.015, 0.015], [-0.015, 0.015], [0, 0.015]] }
  - start: { lift: [0.10, 0.14] }
aim: 0.003
moves:
  - to: [0, 0, [0.10, 0.14]]
    from: held_base
    jitter: 0.01
  - to: [0, 0, 0.05]
    from: held_base
  - to: [0, 0, 0.012]
    from: held_base
  - dwell: [0.3, 0.45]
    gripper: open
  - to: [0, 0, [0.10, 0.14]]
    from: held_base
expect: { rests_on: { object: pan, on: stove4 } }
variants:
  - {}
  - reference: stove1
    setup: [ { put: { object: dish, at: [[0.38, 0.45], [-0.10, 0.45]] } }, { hold: { object: dish, off: *grip } }, { start: { lift: [0.10, 0.14] } } ]
    expect: { rests_on: { object: dish, on: stove1 } }
  - setup: [ { put: { object: pan, at: [[0.40, 0.90], [-0.75, -0.50]] } }, { hold: { object: pan, off: *grip } }, { start: { lift: [0.10, 0.14] } } ]
  - reference: stove1
    setup: [ { put: { object: dish, at: [[0.86, 0.94], [-0.50, -0.05]] } }, { hold: { object: dish, off: *grip } }, { start: { lift: [0.10, 0.14] } } ]
    expect: { rests_on: { object: dish, on: stove1 } }
  - reference: stove3
    setup: [ { put: { object: pan, at: [[0.86, 0.94], [-0.50, -0.05]] } }, { hold: { object: pan, off: *grip } }, { start: { lift: [0.10, 0.14] } } ]
    expect: { rests_on: { object: pan, on: stove3 } }
  - reference: stove2
    setup: [ { put: { object: dish, at: [[0.38, 0.45], [-0.10, 0.45]] } }, { hold: { object: dish, off: *grip } }, { start: { lift: [0.10, 0.14] } } ]
    expect: { rests_on: { object: dish, on: stove2 } }
