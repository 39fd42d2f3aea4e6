; The tutorial's domain (README, "Your own skill from your own recordings"): one action, carried
; out by a skill learned from the CSV demonstrations that ../write_demos.py writes.
(define (domain cups)
  (:requirements :strips :typing)
  (:types cup)
  (:predicates
    (holding ?c - cup)   ; the cup is attached to the closed gripper
    (hand-empty))        ; the gripper holds nothing
  (:action grasp-cup
    :parameters (?c - cup)
    :precondition (hand-empty)
    :effect (and (holding ?c) (not (hand-empty)))))
