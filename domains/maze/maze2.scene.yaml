# Maze 2 of the IS²L paper (experiment 1, Figure 6 bottom): push the cake from c0_4 to c2_1.
# The scene of maze2.pddl (the executor finds it as <problem>.scene.yaml), built to match
# domains/maze/README.md exactly (the single definition of the geometry): a
# 4 x 6 grid of 0.15 m cells with its corner at (0.35, -0.45), rows along +x, columns along +y,
# cell `c<r>_<c>`; walls 0.01 m thick and 0.02 m high on cell edges (interior walls 1 cm shorter
# than the edge so that they never overlap the border), and a border around the grid.
name: maze2
time_step: 0.02
table:
  top: 0.0
  min: [0.25, -0.90]
  max: [1.05, 0.90]
robot:
  start: [0.425, 0.305, 0.04]    # at the cake's left, 2 cm clear, at push height: maze2.pddl starts with (ee-at-left cake)
grid: { corner: [0.35, -0.45], cell: 0.15, rows: 4, columns: 6 }
start_region:            # 20-40 cm above the table over the grid
  min: [0.40, -0.40, 0.20]
  max: [0.80, 0.40, 0.40]
objects:
  - name: cake       # the paper's cake (square, wider and lower than the cylinder), in c0_4
    kind: block
    shape: { box: { size: [0.09, 0.09, 0.06] } }
    at: [0.425, 0.225]
  - { name: border_close, kind: wall, shape: { box: { size: [0.01, 0.9, 0.02] } }, at: [0.35, 0.0] }  # x = 0.35
  - { name: border_far, kind: wall, shape: { box: { size: [0.01, 0.9, 0.02] } }, at: [0.95, 0.0] }  # x = 0.95
  - { name: border_right, kind: wall, shape: { box: { size: [0.59, 0.01, 0.02] } }, at: [0.65, -0.45] }  # y = -0.45
  - { name: border_left, kind: wall, shape: { box: { size: [0.59, 0.01, 0.02] } }, at: [0.65, 0.45] }  # y = 0.45
  - { name: wall_c0_3_c1_3, kind: wall, shape: { box: { size: [0.01, 0.14, 0.02] } }, at: [0.5, 0.075] }  # c0_3|c1_3
  - { name: wall_c0_4_c1_4, kind: wall, shape: { box: { size: [0.01, 0.14, 0.02] } }, at: [0.5, 0.225] }  # c0_4|c1_4
  - { name: wall_c0_5_c1_5, kind: wall, shape: { box: { size: [0.01, 0.14, 0.02] } }, at: [0.5, 0.375] }  # c0_5|c1_5
  - { name: wall_c0_1_c0_2, kind: wall, shape: { box: { size: [0.14, 0.01, 0.02] } }, at: [0.425, -0.15] }  # c0_1|c0_2
  - { name: wall_c1_1_c1_2, kind: wall, shape: { box: { size: [0.14, 0.01, 0.02] } }, at: [0.575, -0.15] }  # c1_1|c1_2
