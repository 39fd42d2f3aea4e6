# How `planner demo press --domain domains/kitchen` teaches the press skill in the simulator: from
# a random pose 20-40 cm above the kitchen, over the button, down through half its 1 cm travel,
# a short dwell, and up again. Demonstrations alternate: the even ones switch stove 4 on, the odd
# ones (stove lit in the setup) switch it off, each direction its own effect label, so that the
# networks know whether the hand is on its way back up from switching on or on its way down to
# switching off (with one label, `stove=on` covered both and press swung after the press).
# The hand presses with its fingers closed, as a real parallel gripper does: open, its pads
# (11 cm apart in MuJoCo) straddle the 6 cm cap and nothing touches it.
# Points are the end-effector's, from the button's top; -0.001 = half the travel (0.005) plus
# 0.6 cm of push, less the 1.5 cm the closed hand reaches below it (the kinematic gripper's
# radius; the physical pads' reach below the pinch point).
reference: button
effect: pressed
aim: 0.004                  # where this person aims: ± 4 mm, the same for every point
moves:
  - to: [0, 0, [0.07, 0.11]]
    gripper: closed
  - to: [0, 0, -0.001]
  - dwell: [0.15, 0.3]
  - to: [0, 0, [0.08, 0.12]]
expect: { toggled: stove4 }
variants:
  - { effect: switched-on, setup: [ { start: random } ] }
  - { effect: switched-off, setup: [ { switch: { stove: stove4, lit: true } }, { start: random } ] }
