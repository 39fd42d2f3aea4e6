domain:
  name: kitchen
  requirements:
  - strips
  - typing
  - negative-preconditions
  - disjunctive-preconditions
  - conditional-effects
  - universal-preconditions
  types:
  - name: food
  - name: container
  - name: stove
  - name: button
  predicates:
  - name: in
    parameters:
    - name: ?f
      type: food
    - name: ?c
      type: container
  - name: holding
    parameters:
    - name: ?f
      type: food
  - name: hand-empty
  - name: on-stove
    parameters:
    - name: ?c
      type: container
    - name: ?s
      type: stove
  - name: lit
    parameters:
    - name: ?s
      type: stove
  - name: controls
    parameters:
    - name: ?b
      type: button
    - name: ?s
      type: stove
  - name: cookware
    parameters:
    - name: ?c
      type: container
  - name: hot
    parameters:
    - name: ?f
      type: food
  - name: carrying
    parameters:
    - name: ?c
      type: container
  actions:
  - name: press-on
    parameters:
    - name: ?b
      type: button
    - name: ?s
      type: stove
    precondition:
      and:
      - atom: controls ?b ?s
      - not:
          atom: lit ?s
      - atom: hand-empty
    effect:
    - add: lit ?s
  - name: press-off
    parameters:
    - name: ?b
      type: button
    - name: ?s
      type: stove
    precondition:
      and:
      - atom: controls ?b ?s
      - atom: lit ?s
      - atom: hand-empty
    effect:
    - delete: lit ?s
    - forall:
        variables:
        - name: ?f
          type: food
        - name: ?c
          type: container
        effects:
        - when:
            condition:
              and:
              - atom: in ?f ?c
              - atom: on-stove ?c ?s
            effects:
            - delete: hot ?f
  - name: grasp
    parameters:
    - name: ?f
      type: food
    - name: ?c
      type: container
    precondition:
      and:
      - atom: in ?f ?c
      - atom: hand-empty
    effect:
    - add: holding ?f
    - delete: in ?f ?c
    - delete: hand-empty
  - name: pick
    parameters:
    - name: ?f
      type: food
    precondition:
      and:
      - atom: hand-empty
      - forall:
          variables:
          - name: ?c
            type: container
          condition:
            not:
              atom: in ?f ?c
    effect:
    - add: holding ?f
    - delete: hand-empty
  - name: release
    parameters:
    - name: ?f
      type: food
    - name: ?c
      type: container
    - name: ?s
      type: stove
    precondition:
      and:
      - atom: holding ?f
      - atom: on-stove ?c ?s
      - or:
        - not:
            atom: cookware ?c
        - atom: lit ?s
    effect:
    - add: in ?f ?c
    - add: hand-empty
    - delete: holding ?f
  - name: fetch
    parameters:
    - name: ?c
      type: container
    precondition:
      and:
      - atom: hand-empty
      - forall:
          variables:
          - name: ?s
            type: stove
          condition:
            not:
              atom: on-stove ?c ?s
    effect:
    - add: carrying ?c
    - delete: hand-empty
  - name: set-on
    parameters:
    - name: ?c
      type: container
    - name: ?s
      type: stove
    precondition:
      and:
      - atom: carrying ?c
      - forall:
          variables:
          - name: ?d
            type: container
          condition:
            not:
              atom: on-stove ?d ?s
    effect:
    - add: on-stove ?c ?s
    - add: hand-empty
    - delete: carrying ?c
  - name: heat
    parameters:
    - name: ?f
      type: food
    - name: ?c
      type: container
    - name: ?s
      type: stove
    precondition:
      and:
      - atom: in ?f ?c
      - atom: on-stove ?c ?s
      - atom: lit ?s
      - atom: hand-empty
    effect:
    - add: hot ?f
