; The paper's task (experiment 3) with the pan knocked off stove 4 before it starts: the plan
; fetches the pan from the table and sets it on an empty stove first (pan_knocked_off.scene.yaml).
(define (problem pan-knocked-off)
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
    (controls button stove4)
    (cookware pan))
  (:goal (and (hot croissant) (in croissant dish) (not (lit stove4)))))
