# How the executor reads the corner: built-in rules, and one written here as an expression.
predicates:
  in: { rule: inside }
  holding: { rule: holding }
  hand-empty: { rule: hand-empty }
  # The food lies on the stove itself: over its burner, its base less than 2 cm above the
  # stove's top, and not in the gripper.
  on-burner:
    rule: expression
    args: [f, s]
    test: "horizontal(f, s) <= radius(s) and z(f) - top(s) < 0.02 and not held(f)"
