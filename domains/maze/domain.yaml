domain:
  name: maze
  requirements:
  - strips
  - typing
  - negative-preconditions
  - equality
  - conditional-effects
  types:
  - name: cell
  - name: pushable
  predicates:
  - name: at
    parameters:
    - name: ?o
      type: pushable
    - name: ?c
      type: cell
  - name: free
    parameters:
    - name: ?c
      type: cell
  - name: step-far
    parameters:
    - name: ?from
      type: cell
    - name: ?to
      type: cell
  - name: step-close
    parameters:
    - name: ?from
      type: cell
    - name: ?to
      type: cell
  - name: step-left
    parameters:
    - name: ?from
      type: cell
    - name: ?to
      type: cell
  - name: step-right
    parameters:
    - name: ?from
      type: cell
    - name: ?to
      type: cell
  - name: ee-at-left
    parameters:
    - name: ?o
      type: pushable
  - name: ee-at-right
    parameters:
    - name: ?o
      type: pushable
  - name: ee-at-front
    parameters:
    - name: ?o
      type: pushable
  - name: ee-at-back
    parameters:
    - name: ?o
      type: pushable
  - name: centred
    parameters:
    - name: ?o
      type: pushable
  actions:
  - name: set-left
    parameters:
    - name: ?o
      type: pushable
    precondition:
      not:
        atom: ee-at-left ?o
    effect:
    - add: ee-at-left ?o
    - forall:
        variables:
        - name: ?p
          type: pushable
        effects:
        - delete: ee-at-right ?p
        - delete: ee-at-front ?p
        - delete: ee-at-back ?p
    - forall:
        variables:
        - name: ?p
          type: pushable
        effects:
        - when:
            condition:
              not:
                equals:
                  left: ?p
                  right: ?o
            effects:
            - delete: ee-at-left ?p
  - name: set-right
    parameters:
    - name: ?o
      type: pushable
    precondition:
      not:
        atom: ee-at-right ?o
    effect:
    - add: ee-at-right ?o
    - forall:
        variables:
        - name: ?p
          type: pushable
        effects:
        - delete: ee-at-left ?p
        - delete: ee-at-front ?p
        - delete: ee-at-back ?p
    - forall:
        variables:
        - name: ?p
          type: pushable
        effects:
        - when:
            condition:
              not:
                equals:
                  left: ?p
                  right: ?o
            effects:
            - delete: ee-at-right ?p
  - name: set-front
    parameters:
    - name: ?o
      type: pushable
    precondition:
      not:
        atom: ee-at-front ?o
    effect:
    - add: ee-at-front ?o
    - forall:
        variables:
        - name: ?p
          type: pushable
        effects:
        - delete: ee-at-left ?p
        - delete: ee-at-right ?p
        - delete: ee-at-back ?p
    - forall:
        variables:
        - name: ?p
          type: pushable
        effects:
        - when:
            condition:
              not:
                equals:
                  left: ?p
                  right: ?o
            effects:
            - delete: ee-at-front ?p
  - name: set-back
    parameters:
    - name: ?o
      type: pushable
    precondition:
      not:
        atom: ee-at-back ?o
    effect:
    - add: ee-at-back ?o
    - forall:
        variables:
        - name: ?p
          type: pushable
        effects:
        - delete: ee-at-left ?p
        - delete: ee-at-right ?p
        - delete: ee-at-front ?p
    - forall:
        variables:
        - name: ?p
          type: pushable
        effects:
        - when:
            condition:
              not:
                equals:
                  left: ?p
                  right: ?o
            effects:
            - delete: ee-at-back ?p
  - name: push-left
    parameters:
    - name: ?o
      type: pushable
    - name: ?from
      type: cell
    - name: ?to
      type: cell
    precondition:
      and:
      - atom: at ?o ?from
      - atom: step-left ?from ?to
      - atom: free ?to
      - atom: ee-at-right ?o
    effect:
    - add: at ?o ?to
    - delete: at ?o ?from
    - add: free ?from
    - delete: free ?to
    - add: centred ?o
  - name: push-right
    parameters:
    - name: ?o
      type: pushable
    - name: ?from
      type: cell
    - name: ?to
      type: cell
    precondition:
      and:
      - atom: at ?o ?from
      - atom: step-right ?from ?to
      - atom: free ?to
      - atom: ee-at-left ?o
    effect:
    - add: at ?o ?to
    - delete: at ?o ?from
    - add: free ?from
    - delete: free ?to
    - add: centred ?o
  - name: push-close
    parameters:
    - name: ?o
      type: pushable
    - name: ?from
      type: cell
    - name: ?to
      type: cell
    precondition:
      and:
      - atom: at ?o ?from
      - atom: step-close ?from ?to
      - atom: free ?to
      - atom: ee-at-back ?o
    effect:
    - add: at ?o ?to
    - delete: at ?o ?from
    - add: free ?from
    - delete: free ?to
    - add: centred ?o
  - name: push-far
    parameters:
    - name: ?o
      type: pushable
    - name: ?from
      type: cell
    - name: ?to
      type: cell
    precondition:
      and:
      - atom: at ?o ?from
      - atom: step-far ?from ?to
      - atom: free ?to
      - atom: ee-at-front ?o
    effect:
    - add: at ?o ?to
    - delete: at ?o ?from
    - add: free ?from
    - delete: free ?to
    - add: centred ?o
