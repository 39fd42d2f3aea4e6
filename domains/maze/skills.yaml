# Binds each action of the maze domain to an IS²L skill learned from demos/<skill>/*.mcap
# (recorded by the scripted teacher in teach.scene.yaml, the maze grid with both objects:
# one-cell pushes and the four sets). The object pushed is the reference of every skill; no
# high-level state conditions them (experiment 1 uses low-level states only). A set starts from
# a random pose 20-40 cm above the grid; its demonstrations glide down to the side from 13-17 cm
# away, so its fine network answers within 20 cm of the object (the default 10 cm would leave
# the last glide, where the hand must come in along the axis, to the coarse network's 5.7 cm
# distance bins). `fine: auto` chooses each skill's fine resolution by learning and evaluating
# it with 7 to 17 relation positions a side (`planner skill show` prints the trials): the sets,
# which must end 7 cm beside the object, settled 1.5 cm off with the default 7 (3.3 cm distance
# bins) when executed per control cycle; the pushes, whose data are sparser, keep coarser bins.
# `fine_within` stays set by hand: with `auto` the pushes (3-4 cm chosen) scored 96-100% in
# `skill eval` and set-right (7.5 cm) 100%, but maze 1 reached its goal in 102-103 of 110 runs
# instead of 107 (pushes in row 0 stalling): the evaluation's push succeeds within 2 cm of the
# demonstrated displacement and its set within 1 cm of the end, looser than what maze 1 needs.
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
    fine: auto
  set-right:
    skill: set-right
    reference: o
    effect: at-right
    start: random
    fine_within: 0.2
    fine: auto
  set-front:
    skill: set-front
    reference: o
    effect: at-front
    start: random
    fine_within: 0.2
    fine: auto
  set-back:
    skill: set-back
    reference: o
    effect: at-back
    start: random
    fine_within: 0.2
    fine: auto
  push-left:
    skill: push-left
    reference: o
    effect: pushed-left
    fine: auto
  push-right:
    skill: push-right
    reference: o
    effect: pushed-right
    fine: auto
  push-far:
    skill: push-far
    reference: o
    effect: pushed-far
    fine: auto
  push-close:
    skill: push-close
    reference: o
    effect: pushed-close
    fine: auto
