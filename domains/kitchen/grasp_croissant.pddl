; Experiment 2's second test (paper Figure 9b): grasp the croissant while it is moved twice and
; the arm is pushed three times (`--perturb displaced-and-moved-twice`). Only a completed grasp
; reaches this goal.
(define (problem grasp-croissant)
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
  (:goal (holding croissant)))
