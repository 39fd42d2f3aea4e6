# How the executor reads a maze (grid convention in README.md: 0.15 m cells, corner at
# (0.35, -0.45), rows along +x, columns along +y, cells named c<row>_<col>). The step-* facts
# (where the walls are not) are static and come from the problem's :init.
predicates:
  at: { rule: cell-of, origin: [0.35, -0.45], size: 0.15, pattern: "c{row}_{col}" }
  free: { rule: cell-free, origin: [0.35, -0.45], size: 0.15, pattern: "c{row}_{col}" }
  ee-at-left: { rule: end-effector-at, side: left }
  ee-at-right: { rule: end-effector-at, side: right }
  ee-at-front: { rule: end-effector-at, side: front }
  ee-at-back: { rule: end-effector-at, side: back }
