# Binds each action of the maze domain to an IS²L skill learned from demos/<skill>/*.mcap
# (recorded by the scripted teacher in teach.scene.yaml, the maze grid with both objects:
# one-cell pushes and the four sets). The object pushed is the reference of every skill; no
# high-level state conditions them (experiment 1 uses low-level states only). A set starts from
# a random pose 20-40 cm above the grid; its demonstrations glide down to the side from 13-17 cm
# away, so its fine network answers within 20 cm of the object (the default 10 cm would leave
# the last glide, where the hand must come in along the axis, to the coarse network's 5.7 cm
# distance bins).
defaults:
  timeout: 20
  patience: 3

actions:
  set-left:
    skill: set-left
    reference: o
    effect: at-left
    start: random
    fine_within: 0.2
  set-right:
    skill: set-right
    reference: o
    effect: at-right
    start: random
    fine_within: 0.2
  set-front:
    skill: set-front
    reference: o
    effect: at-front
    start: random
    fine_within: 0.2
  set-back:
    skill: set-back
    reference: o
    effect: at-back
    start: random
    fine_within: 0.2
  push-left:
    skill: push-left
    reference: o
    effect: pushed-left
  push-right:
    skill: push-right
    reference: o
    effect: pushed-right
  push-far:
    skill: push-far
    reference: o
    effect: pushed-far
  push-close:
    skill: push-close
    reference: o
    effect: pushed-close
