# How the executor reads the kitchen: one built-in rule per predicate that actions change (or
# that the world may change behind the plan's back). `controls` and `cookware` have no rule: they
# are static and come from the problem's :init.
predicates:
  in: { rule: inside, floor: 0.015 }   # the food rests within the container's rim, on its floor
  holding: { rule: holding }           # the gripper's sensor reports the food attached
  carrying: { rule: holding }          # a container taken by its handle
  hand-empty: { rule: hand-empty }
  on-stove: { rule: on, tolerance: 0.02 }
  lit: { rule: attribute, attribute: lit, equals: true }
  hot: { rule: attribute, attribute: temperature, equals: hot }
