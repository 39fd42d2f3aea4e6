# The shipped kitchen (scene.yaml) with the croissant already warm in its dish: where the grasp
# is also shown taking warm food from the dish (demos/grasp/grasp-from-dish-*.mcap), so that `pick`,
# which reuses the grasp's from-dish effect, can recover food knocked out after or during heating
# (issue 26). Conditioning on the temperature is kept, not learned away: the data could not tell
# this unseen combination from the cold croissant in the pan, whose grasp must stall (the paper's
# forced cold grasp). demos/README.md has the commands.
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
  radius: 0.015
  grasp_tolerance: 0.025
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
    temperature: warm
  - name: button
    kind: button
    shape: { button: { radius: 0.03, height: 0.04, travel: 0.01 } }
    at: [0.45, -0.30]
    controls: [stove4]
