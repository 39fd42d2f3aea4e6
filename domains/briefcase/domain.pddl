; Briefcase world (Pednault's ADL example) with a size rule: moving the briefcase moves everything
; in it (a universally quantified conditional effect); a small item fits in any time, a large one
; only into an empty briefcase (a disjunction over a universal precondition).
(define (domain briefcase)
  (:requirements :adl)
  (:types portable location)
  (:predicates
    (at ?y - portable ?x - location)
    (in ?x - portable)
    (is-at ?x - location)
    (small ?x - portable))

  (:action move
    :parameters (?m ?l - location)
    :precondition (and (is-at ?m) (not (= ?m ?l)))
    :effect (and (is-at ?l) (not (is-at ?m))
                 (forall (?x - portable)
                   (when (in ?x) (and (at ?x ?l) (not (at ?x ?m)))))))

  (:action take-out
    :parameters (?x - portable)
    :precondition (in ?x)
    :effect (not (in ?x)))

  (:action put-in
    :parameters (?x - portable ?l - location)
    :precondition (and (not (in ?x)) (at ?x ?l) (is-at ?l)
                       (or (small ?x)
                           (forall (?y - portable) (not (in ?y)))))
    :effect (in ?x)))
