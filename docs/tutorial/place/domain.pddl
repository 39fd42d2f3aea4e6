; The teaching tutorial's domain (README, "Teach a skill in the simulator"): take the food out of
; its container, put it down on a bare stove. Both skills are taught by the teaching files in
; demos/<skill>/teach.yaml; `on-burner` is perceived by an expression rule (perception.yaml).
(define (domain corner)
  (:requirements :strips :typing)
  (:types food container stove)
  (:predicates
    (in ?f - food ?c - container)    ; the food lies within the container's rim
    (holding ?f - food)              ; the food is attached to the closed gripper
    (hand-empty)                     ; the gripper holds nothing
    (bare ?s - stove)                ; nothing stands on the stove (static)
    (on-burner ?f - food ?s - stove)) ; the food lies on the stove itself
  (:action take
    :parameters (?f - food ?c - container)
    :precondition (and (in ?f ?c) (hand-empty))
    :effect (and (holding ?f) (not (in ?f ?c)) (not (hand-empty))))
  (:action place
    :parameters (?f - food ?s - stove)
    :precondition (and (holding ?f) (bare ?s))
    :effect (and (on-burner ?f ?s) (hand-empty) (not (holding ?f)))))
