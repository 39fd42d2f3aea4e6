# Take the food out of its container: over it, down to its centre, close, lift.
reference: croissant
effect: taken
setup:
  - start: random
aim: 0.004
moves:
  - to: [0, 0, [0.07, 0.12]]       # over the food, from its top
    jitter: 0.015
    gripper: open
  - to: [0, 0, 0]
    from: centre                    # the gripper closes around the food's centre
  - dwell: [0.3, 0.45]
    gripper: closed
  - to: [0, 0, [0.12, 0.18]]
    from: centre
expect: { holding: croissant }
