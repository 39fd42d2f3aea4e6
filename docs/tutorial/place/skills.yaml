# Each action's skill, learned from demos/<skill>/*.mcap (recorded by `planner demo SKILL
# --domain .` from demos/<skill>/teach.yaml) on the first run and cached.
actions:
  take:
    skill: take
    reference: f
    effect: taken
    states:
      grasped: "(holding ?f)"
    start: random
  place:
    skill: place
    reference: s
    effect: placed
    states:
      grasped: "(holding ?f)"
