# Binds each action of domain.pddl to an IS²L skill learned from its demonstrations in
# demos/<skill>/ (MCAP or CSV files; `planner demo SKILL --domain .` records them from teach.yaml).
#
# - reference: the action parameter whose object the relation state δ is measured to;
# - effect: the demonstrated effect label, `{?x}` standing for the action's argument;
# - states: the high-level states the skill's networks are conditioned on, and where each value
#   comes from (a perceived fact, or an object attribute);
# - start: random puts the end-effector at a random pose 20-40 cm above the table first, as in
#   the paper's experiment 3 ("before the grasp and press actions"); start: { lift: H } lifts
#   the end-effector H metres first, as the release demonstrations do;
# - timeout / patience: simulated seconds before the action, or its lack of progress, stalls;
# - fine_within: auto chooses where the fine network takes over by evaluating the learned skill
#   in the run's loop (0.03-0.20 m; `planner skill show` prints the trials; every kitchen skill
#   scores 100% at each candidate now, so each keeps the default 0.10 m).
defaults:
  timeout: 30
  patience: 4

actions:
  press-on:
    skill: press
    fine_within: auto
    reference: b
    effect: switched-on
    states:
      stove: { attribute: lit, of: s, values: { "true": "on", "false": "off" } }
    start: random
  press-off:
    skill: press
    fine_within: auto
    reference: b
    effect: switched-off
    states:
      stove: { attribute: lit, of: s, values: { "true": "on", "false": "off" } }
    start: random
  grasp:
    skill: grasp
    fine_within: auto
    reference: f
    effect: "from-{?c}"
    states:
      grasped: "(holding ?f)"
      temperature: { attribute: temperature, of: f }
    start: random
  # Food lying in no container (knocked onto a stove or the table) is taken from above as from
  # the dish: the same skill and demonstrations, δ measured to the food wherever it lies.
  pick:
    skill: grasp
    fine_within: auto
    reference: f
    effect: from-dish
    states:
      grasped: "(holding ?f)"
      temperature: { attribute: temperature, of: f }
    start: random
  release:
    skill: release
    fine_within: auto
    reference: c
    effect: "into-{?c}"
    states:
      grasped: "(holding ?f)"
    start: { lift: 0.10 }
  # A container that stands on no stove (moved or knocked off) is taken by its handle and set
  # down on a free stove; both skills are taught by their teaching files (demos/*/teach.yaml).
  fetch:
    skill: fetch
    fine_within: auto
    reference: c
    effect: fetched
    states:
      grasped: "(carrying ?c)"
    # Measured to the handle, where the hand closes: measured to the container's centre, 11-13
    # cm away, the hand hovered over the handle where the relation bins are 5 cm wide.
    reference_point: handle
    start: random
  set-on:
    skill: set-on
    fine_within: auto
    reference: s
    # Measured from the carried container, not the hand: the hand holds the handle, which
    # points towards the robot from wherever the container was taken.
    tool: c
    effect: set-down
    states:
      grasped: "(carrying ?c)"
    start: { lift: 0.12 }              # as the demonstrations start: lifted where fetch closed
  # Heating is waiting, hands off, until the croissant is observed hot.
  heat:
    wait: true
    timeout: 60
