; The kitchen with the cold croissant already in the pan on the unlit stove 4: heat it and bring it
; to the dish, with the stove switched off at the end.
(define (problem croissant-in-pan)
  (:domain kitchen)
  (:objects
    croissant - food
    dish pan - container
    stove1 stove2 stove3 stove4 - stove
    button - button)
  (:init
    (in croissant pan)
    (hand-empty)
    (on-stove dish stove1)
    (on-stove pan stove4)
    (controls button stove4)
    (cookware pan))
  (:goal (and (hot croissant) (in croissant dish) (not (lit stove4)))))
