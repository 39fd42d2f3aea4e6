; The kitchen with stove 4 already lit: heat the croissant and bring it back to the dish, with the
; stove switched off at the end (the paper's task without the first press).
(define (problem stove-on)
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
    (cookware pan)
    (lit stove4))
  (:goal (and (hot croissant) (in croissant dish) (not (lit stove4)))))
