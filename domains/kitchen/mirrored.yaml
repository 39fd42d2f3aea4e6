problem:
  name: heat-croissant-mirrored
  domain: kitchen
  objects:
  - name: croissant
    type: food
  - name: dish
    type: container
  - name: pan
    type: container
  - name: stove1
    type: stove
  - name: stove2
    type: stove
  - name: stove3
    type: stove
  - name: stove4
    type: stove
  - name: button
    type: button
  init:
  - atom: in croissant dish
  - atom: hand-empty
  - atom: on-stove dish stove1
  - atom: on-stove pan stove4
  - atom: controls button stove4
  - atom: cookware pan
  goal:
    and:
    - atom: hot croissant
    - atom: in croissant dish
    - not:
        atom: lit stove4
