predicates:
  holding: { rule: holding }       # the gripper's sensor reports the mug attached
  hand-empty: { rule: hand-empty }
