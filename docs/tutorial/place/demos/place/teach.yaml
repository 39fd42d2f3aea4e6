# Put the held food down on the bare stove: from where the take ended, over the stove, down until
# the food's base is 4 cm above it (the food, taken at its centre, hangs 2 cm under the
# end-effector), open: it drops onto the stove; up. Opening lower made the learned skill stall
# (measured over 100 runs of `planner experiment place_croissant.pddl`: food base 1 cm above the
# stove 58 reached the goal, 2 cm 86, 3 cm 96, 4 cm 100). In the runs that stalled, the arm
# hovered just above the stove with the gripper closed and never reached the positions where the
# demonstrations opened it.
reference: stove
effect: placed
setup:
  - hold: croissant
  - start: { above: [[-0.05, 0.05], [0.15, 0.30], [0.14, 0.20]] }
aim: 0.004
moves:
  - to: [0, 0, [0.08, 0.12]]
    jitter: 0.01
  - to: [0, 0, 0.06]               # the end-effector 6 cm above the stove's top
  - dwell: [0.3, 0.45]
    gripper: open
  - to: [0, 0, [0.10, 0.14]]
expect: { rests_on: { object: croissant, on: stove } }
