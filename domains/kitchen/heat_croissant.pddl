; Experiment 3 of the IS²L paper: heat the croissant in the pan and bring it back to the dish, with
; the stove switched off at the end.
(define (problem heat-croissant)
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
