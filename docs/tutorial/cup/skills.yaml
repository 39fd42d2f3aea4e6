actions:
  grasp-cup:
    skill: cup-grasp
    file: cup-grasp.skill.json     # written by `planner learn -o`
    reference: c                   # the relation state is measured to the cup
    effect: grasped                # the label in the demonstrations' `# effect:` line
    states:
      grasped: "(holding ?c)"      # the demonstrations' state:grasped column
    start: random
