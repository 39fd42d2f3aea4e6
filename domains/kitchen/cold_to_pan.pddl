; Experiment 2 of the IS²L paper (section 4.2.2): put the cold croissant from the dish into the pan.
; The pan is cookware, so its stove must be lit before the croissant goes in.
(define (problem cold-to-pan)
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
  (:goal (in croissant pan)))
