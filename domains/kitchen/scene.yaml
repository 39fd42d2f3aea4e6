# The kitchen of the IS²L paper's experiments 2 and 3 (Maestre et al. 2019, Figure 7): four stoves
# in a row on the table in front of the robot, a dish on stove 1, a pan on stove 4, a croissant in
# the dish, and the button that switches stove 4 (the PDDL's `(controls button stove4)`).
#
# Robot base frame, metres: x away from the robot, y to its left, z up; the frame's origin is
# taken at the height of the table top. Positions (`at`) are the centres of the objects' bases;
# `on` centres an object on (or in) another. Stove 1 is on the robot's left, stove 4 on its right,
# next to the right arm that does the work, with the button in front of stove 4.
name: kitchen
time_step: 0.02          # 50 Hz, as the demonstrations are sampled
table:
  top: 0.0
  min: [0.25, -0.90]     # 180 x 80 cm (paper 4.2.1)
  max: [1.05, 0.90]
robot:                   # Baxter's right arm
  start: [0.45, -0.15, 0.30]
  openness: 100
  shoulder: [0.06, -0.26, 0.35]
  reach: 0.95
  speed_limit: 0.5       # m/s
  gripper_rate: 500      # openness per second: 0.2 s from open to closed
  radius: 0.015          # the kinematic hand: the sphere it pushes and presses with
  grasp_tolerance: 0.025
  fingers:               # the physical hand (MuJoCo): a parallel two-finger gripper
    max_gap: 0.11        # between the open pads (openness 100)
    pad_width: 0.024
    pad_thickness: 0.008
    pad_below: 0.015     # how far the pads reach below the end-effector point
    pad_above: 0.025     # where the palm begins
    force: 15            # newtons a finger
sensing:
  position_noise: 0.001  # OptiTrack-like, 1 mm
heat:                    # "after few seconds" (paper 4.2.3)
  warm_after: 4.0
  hot_after: 4.0
  cool_after: 120.0
start_region:            # 20-40 cm above the table over the kitchen (paper 4.2.3)
  min: [0.45, -0.35, 0.20]
  max: [0.75, 0.35, 0.40]
objects:
  - name: stove1
    kind: stove
    shape: { cylinder: { radius: 0.085, height: 0.01 } }
    at: [0.65, 0.30]
    lit: false
  - name: stove2
    kind: stove
    shape: { cylinder: { radius: 0.085, height: 0.01 } }
    at: [0.65, 0.10]
    lit: false
  - name: stove3
    kind: stove
    shape: { cylinder: { radius: 0.085, height: 0.01 } }
    at: [0.65, -0.10]
    lit: false
  - name: stove4
    kind: stove
    shape: { cylinder: { radius: 0.085, height: 0.01 } }
    at: [0.65, -0.30]
    lit: false
  - name: dish
    kind: container
    shape: { container: { radius: 0.085, height: 0.025, wall: 0.008 } }
    on: stove1
  - name: pan
    kind: container
    shape: { container: { radius: 0.095, height: 0.05, wall: 0.008 } }
    on: stove4
  - name: croissant
    kind: food
    shape: { box: { size: [0.09, 0.05, 0.04] } }
    on: dish
    temperature: cold
  - name: button
    kind: button
    shape: { button: { radius: 0.03, height: 0.04, travel: 0.01 } }
    at: [0.45, -0.30]
    controls: [stove4]
