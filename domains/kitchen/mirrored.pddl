; Experiment 3 in the kitchen mirrored left to right (mirrored.scene.yaml, paired by name): the
; same task as heat_croissant.pddl with every object on the other side of the arm, so that the
; skills are measured from both sides (issue 26; docs/results.md, "Neighbour-rule ablation").
(define (problem heat-croissant-mirrored)
  (:domain kitchen)
  (:objects
    croissant - food
    dish pan - container
    stove1 stove2 stove3 stove4 - stove
    button - button)
  (:init
    (in croissant dish)
    (hand-empty)
    (on-stove dish stove1)
    (on-stove pan stove4)
    (controls button stove4)
    (cookware pan))
  (:goal (and (hot croissant) (in croissant dish) (not (lit stove4)))))
