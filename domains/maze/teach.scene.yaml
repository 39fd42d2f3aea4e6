# The scene the scripted teacher demonstrates the maze skills in (domains/regenerate-demos.sh):
# the maze geometry of README.md (a 4 x 6 grid of 0.15 m cells with its corner at (0.35, -0.45),
# rows along +x, columns along +y, inside a border wall 0.01 m thick and 0.02 m high) with both
# mazes' objects, the cylinder of maze 1 and the cake of maze 2, parked beside the grid. Each
# demonstration takes one of them (alternately, by demonstration index) into a cell the teacher
# draws at random, so that the skills see both objects in every part of the grid. No interior
# walls: the walls are lower than the end-effector at push height, so they only decide which
# pushes a maze allows, and a push or a set is the same motion next to a wall as away from one.
name: maze-teaching
time_step: 0.02
table:
  top: 0.0
  min: [0.25, -0.90]
  max: [1.05, 0.90]
robot:
  start: [0.325, 0.225, 0.30]
grid: { corner: [0.35, -0.45], cell: 0.15, rows: 4, columns: 6 }
start_region:            # 20-40 cm above the table over the grid
  min: [0.40, -0.40, 0.20]
  max: [0.80, 0.40, 0.40]
objects:
  - name: cylinder   # maze 1's object, parked beside the grid
    kind: block
    shape: { cylinder: { radius: 0.035, height: 0.10 } }
    at: [0.45, -0.63]
  - name: cake       # maze 2's object, parked beside the grid
    kind: block
    shape: { box: { size: [0.09, 0.09, 0.06] } }
    at: [0.65, -0.63]
  - { name: border_close, kind: wall, shape: { box: { size: [0.01, 0.9, 0.02] } }, at: [0.35, 0.0] }  # x = 0.35
  - { name: border_far, kind: wall, shape: { box: { size: [0.01, 0.9, 0.02] } }, at: [0.95, 0.0] }  # x = 0.95
  - { name: border_right, kind: wall, shape: { box: { size: [0.59, 0.01, 0.02] } }, at: [0.65, -0.45] }  # y = -0.45
  - { name: border_left, kind: wall, shape: { box: { size: [0.59, 0.01, 0.02] } }, at: [0.65, 0.45] }  # y = 0.45
