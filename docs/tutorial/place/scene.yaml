# The teaching tutorial's kitchen corner: a croissant in a dish on the table, and the stove it
# is to be put down on.
name: corner
table: { top: 0.0, min: [0.25, -0.60], max: [1.00, 0.60] }
start_region: { min: [0.45, -0.15, 0.20], max: [0.70, 0.35, 0.40] }
objects:
  - name: stove
    kind: stove
    shape: { cylinder: { radius: 0.085, height: 0.01 } }
    at: [0.65, 0.05]
  - name: dish
    kind: container
    shape: { container: { radius: 0.085, height: 0.025, wall: 0.008 } }
    at: [0.65, 0.30]
  - name: croissant
    kind: food
    shape: { box: { size: [0.09, 0.05, 0.04] } }
    on: dish
