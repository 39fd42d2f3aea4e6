# How the executor reads a maze (grid convention in README.md: 0.15 m cells, corner at
# (0.35, -0.45), rows along +x, columns along +y, cells named c<row>_<col>). The step-* facts
# (where the walls are not) are static and come from the problem's :init.
#
# An object is `at` the cell its centre lies in, and `centred` when it is within 1 cm of that
# cell's centre along the grid axis from the end-effector to the object (the axis a push moves
# it along) and within 2.5 cm across it (what a push cannot correct: the previous,
# perpendicular push stopping up to 1 cm short). Pushes add `centred`, so a push is done when
# the object has travelled the whole cell. A cell is `free` when no object's centre lies in it.
#
# The end-effector is at a side of the object when it stands where the set demonstrations leave
# it and the pushes keep it: against that side or up to 5 cm clear of it (the set demos stop
# 1-2.5 cm clear), within 1.5 cm of the object's axis (the gripper's face is 3 cm wide), at
# most 5.5 cm above its base (push height is 4 cm). Looser, and a set would end before the hand
# is where a push starts from.
predicates:
  at: { rule: cell-of, origin: [0.35, -0.45], size: 0.15, pattern: "c{row}_{col}" }
  centred: { rule: cell-centred, origin: [0.35, -0.45], size: 0.15, within: 0.01, across: 0.025 }
  free: { rule: cell-free, origin: [0.35, -0.45], size: 0.15, pattern: "c{row}_{col}" }
  ee-at-left: { rule: end-effector-at, side: left, max_distance: 0.05, across: 0.015, max_height: 0.055 }
  ee-at-right: { rule: end-effector-at, side: right, max_distance: 0.05, across: 0.015, max_height: 0.055 }
  ee-at-front: { rule: end-effector-at, side: front, max_distance: 0.05, across: 0.015, max_height: 0.055 }
  ee-at-back: { rule: end-effector-at, side: back, max_distance: 0.05, across: 0.015, max_height: 0.055 }
