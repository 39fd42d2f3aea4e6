# The tutorial's table: one mug, where none of the demonstrations had their cup.
name: cups
table: { top: 0.0, min: [0.25, -0.60], max: [1.00, 0.60] }
start_region: { min: [0.40, -0.25, 0.25], max: [0.55, 0.25, 0.40] }
objects:
  - name: mug
    kind: food               # the kind the simulated gripper can grasp
    shape: { box: { size: [0.06, 0.06, 0.08] } }
    at: [0.64, 0.02]
