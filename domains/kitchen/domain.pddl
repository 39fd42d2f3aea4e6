; The kitchen of the IS²L paper (Maestre et al. 2019, section 4.2.3, Figure 7): four stoves, a dish
; on stove 1, a pan on stove 4, a croissant in the dish and a button that switches stove 4.
;
; Modelling choices, each so that the cost-optimal plan is the paper's sequence:
; - `release` into a pan needs its stove lit (the pan is preheated), so the button is pressed first;
; - `press-off` cools any food left in a pan on that stove (conditional effect), so the croissant is
;   taken back to the dish before the stove is switched off;
; - `heat` stands for waiting, hands off, until the food is hot in a container on a lit stove;
; - `pick` takes food that lies in no container (knocked onto a stove or the table): it is only
;   applicable then, so it never competes with `grasp` in the paper's plan, and it makes a
;   croissant moved out of its dish recoverable;
; - `fetch` takes a container by its handle when it stands on no stove (knocked or moved off), and
;   `set-on` puts the carried container down on a stove nothing stands on: both are only
;   applicable then, so they never enter the paper's plan, and a container moved anywhere on the
;   table is brought back.
(define (domain kitchen)
  (:requirements :strips :typing :negative-preconditions :disjunctive-preconditions
                 :conditional-effects :universal-preconditions)
  (:types
    food container stove button - object)
  (:predicates
    (in ?f - food ?c - container)          ; the food lies within the container's rim
    (holding ?f - food)                    ; the food is attached to the closed gripper
    (hand-empty)                           ; the gripper holds nothing
    (on-stove ?c - container ?s - stove)   ; the container stands on the stove
    (lit ?s - stove)                       ; the stove is on
    (controls ?b - button ?s - stove)      ; pressing the button toggles the stove
    (cookware ?c - container)              ; a container that must be preheated before use
    (hot ?f - food)                        ; the food's temperature level is hot
    (carrying ?c - container))             ; the container hangs in the gripper by its handle

  (:action press-on
    :parameters (?b - button ?s - stove)
    :precondition (and (controls ?b ?s) (not (lit ?s)) (hand-empty))
    :effect (lit ?s))

  (:action press-off
    :parameters (?b - button ?s - stove)
    :precondition (and (controls ?b ?s) (lit ?s) (hand-empty))
    :effect (and (not (lit ?s))
                 (forall (?f - food ?c - container)
                   (when (and (in ?f ?c) (on-stove ?c ?s)) (not (hot ?f))))))

  (:action grasp
    :parameters (?f - food ?c - container)
    :precondition (and (in ?f ?c) (hand-empty))
    :effect (and (holding ?f) (not (in ?f ?c)) (not (hand-empty))))

  (:action pick
    :parameters (?f - food)
    :precondition (and (hand-empty) (forall (?c - container) (not (in ?f ?c))))
    :effect (and (holding ?f) (not (hand-empty))))

  (:action release
    :parameters (?f - food ?c - container ?s - stove)
    :precondition (and (holding ?f) (on-stove ?c ?s) (or (not (cookware ?c)) (lit ?s)))
    :effect (and (in ?f ?c) (hand-empty) (not (holding ?f))))

  (:action fetch
    :parameters (?c - container)
    :precondition (and (hand-empty) (forall (?s - stove) (not (on-stove ?c ?s))))
    :effect (and (carrying ?c) (not (hand-empty))))

  (:action set-on
    :parameters (?c - container ?s - stove)
    :precondition (and (carrying ?c) (forall (?d - container) (not (on-stove ?d ?s))))
    :effect (and (on-stove ?c ?s) (hand-empty) (not (carrying ?c))))

  (:action heat
    :parameters (?f - food ?c - container ?s - stove)
    :precondition (and (in ?f ?c) (on-stove ?c ?s) (lit ?s) (hand-empty))
    :effect (hot ?f)))
