# Binds each action of the maze domain to an IS²L skill learned from demos/<skill>/*.mcap
# (recorded by the scripted teacher in maze 1: one-cell pushes and the four sets). The object
# pushed is the reference of every skill; no high-level state conditions them (experiment 1
# uses low-level states only). A set starts from a random pose 20-40 cm above the grid.
defaults:
  timeout: 20
  patience: 3

actions:
  set-left:
    skill: set-left
    reference: o
    effect: at-left
    start: random
  set-right:
    skill: set-right
    reference: o
    effect: at-right
    start: random
  set-front:
    skill: set-front
    reference: o
    effect: at-front
    start: random
  set-back:
    skill: set-back
    reference: o
    effect: at-back
    start: random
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
