; Grid tour: a robot steps between adjacent cells of a grid and must visit every cell. Every
; unvisited cell is a landmark, and a greedy search on h_FF alone wanders between them.
(define (domain visitall)
  (:requirements :typing)
  (:types cell)
  (:predicates
    (robot-at ?c - cell)
    (adjacent ?from ?to - cell)
    (visited ?c - cell))

  (:action step
    :parameters (?from ?to - cell)
    :precondition (and (robot-at ?from) (adjacent ?from ?to))
    :effect (and (not (robot-at ?from)) (robot-at ?to) (visited ?to))))
