; Experiment 1 of the IS²L paper (Maestre et al. 2019, section 4.2.1, Figure 6): push an object
; through a maze of walls on the table. The grid convention (cell names, size, frame) is in README.md.
;
; - `(at ?o ?c)`: the object stands in cell ?c; `(free ?c)`: no object stands in ?c.
; - `(centred ?o)`: the object stands at the centre of its cell (within 1.4 cm along x and y): a
;   push is done when the object has travelled the whole cell, the distance the paper's designer
;   chose, not when it is just over the edge.
; - `(step-far ?from ?to)` etc.: ?to is the neighbour of ?from in that direction and no wall
;   separates them (far = +x, close = -x, left = +y, right = -y, in the robot base frame).
; - `(ee-at-left ?o)` etc.: the end-effector stands at that side of the object: left (+y side),
;   right (-y side), front (the close side, -x), back (the far side, +x).
; - A push moves the object one cell; it needs the end-effector on the side opposite the motion
;   and leaves it on that same side, so pushes in one direction chain without a new `set`.
(define (domain maze)
  (:requirements :strips :typing :negative-preconditions :equality :conditional-effects)
  (:types cell pushable - object)
  (:predicates
    (at ?o - pushable ?c - cell)
    (free ?c - cell)
    (step-far ?from ?to - cell)
    (step-close ?from ?to - cell)
    (step-left ?from ?to - cell)
    (step-right ?from ?to - cell)
    (ee-at-left ?o - pushable)
    (ee-at-right ?o - pushable)
    (ee-at-front ?o - pushable)
    (ee-at-back ?o - pushable)
    (centred ?o - pushable))

  ; Each set action moves the end-effector to one side of ?o and away from every other side of
  ; every object, since the end-effector is in one place only.
  (:action set-left
    :parameters (?o - pushable)
    :precondition (not (ee-at-left ?o))
    :effect (and (ee-at-left ?o)
                 (forall (?p - pushable)
                   (and (not (ee-at-right ?p)) (not (ee-at-front ?p)) (not (ee-at-back ?p))))
                 (forall (?p - pushable) (when (not (= ?p ?o)) (not (ee-at-left ?p))))))

  (:action set-right
    :parameters (?o - pushable)
    :precondition (not (ee-at-right ?o))
    :effect (and (ee-at-right ?o)
                 (forall (?p - pushable)
                   (and (not (ee-at-left ?p)) (not (ee-at-front ?p)) (not (ee-at-back ?p))))
                 (forall (?p - pushable) (when (not (= ?p ?o)) (not (ee-at-right ?p))))))

  (:action set-front
    :parameters (?o - pushable)
    :precondition (not (ee-at-front ?o))
    :effect (and (ee-at-front ?o)
                 (forall (?p - pushable)
                   (and (not (ee-at-left ?p)) (not (ee-at-right ?p)) (not (ee-at-back ?p))))
                 (forall (?p - pushable) (when (not (= ?p ?o)) (not (ee-at-front ?p))))))

  (:action set-back
    :parameters (?o - pushable)
    :precondition (not (ee-at-back ?o))
    :effect (and (ee-at-back ?o)
                 (forall (?p - pushable)
                   (and (not (ee-at-left ?p)) (not (ee-at-right ?p)) (not (ee-at-front ?p))))
                 (forall (?p - pushable) (when (not (= ?p ?o)) (not (ee-at-back ?p))))))

  ; Push left (+y): the end-effector pushes from the object's right side.
  (:action push-left
    :parameters (?o - pushable ?from ?to - cell)
    :precondition (and (at ?o ?from) (step-left ?from ?to) (free ?to) (ee-at-right ?o))
    :effect (and (at ?o ?to) (not (at ?o ?from)) (free ?from) (not (free ?to)) (centred ?o)))

  ; Push right (-y): from the object's left side.
  (:action push-right
    :parameters (?o - pushable ?from ?to - cell)
    :precondition (and (at ?o ?from) (step-right ?from ?to) (free ?to) (ee-at-left ?o))
    :effect (and (at ?o ?to) (not (at ?o ?from)) (free ?from) (not (free ?to)) (centred ?o)))

  ; Push close (-x, towards the robot): from the object's back (far) side.
  (:action push-close
    :parameters (?o - pushable ?from ?to - cell)
    :precondition (and (at ?o ?from) (step-close ?from ?to) (free ?to) (ee-at-back ?o))
    :effect (and (at ?o ?to) (not (at ?o ?from)) (free ?from) (not (free ?to)) (centred ?o)))

  ; Push far (+x, away from the robot): from the object's front (close) side.
  (:action push-far
    :parameters (?o - pushable ?from ?to - cell)
    :precondition (and (at ?o ?from) (step-far ?from ?to) (free ?to) (ee-at-front ?o))
    :effect (and (at ?o ?to) (not (at ?o ?from)) (free ?from) (not (free ?to)) (centred ?o))))
