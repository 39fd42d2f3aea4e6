; Lifts with action costs: passengers ride elevators between floors. Slow elevators serve one
; zone of consecutive floors (neighbouring zones share a floor), fast ones every even floor of
; the building; travelling costs a fixed stop cost plus a per-floor cost that differs between
; the two kinds (see the problems' travel-cost). Boarding and leaving cost nothing. Capacities
; are counted with load levels.
(define (domain elevators)
  (:requirements :typing :action-costs)
  (:types elevator passenger floor level)
  (:predicates
    (lift-at ?e - elevator ?f - floor)
    (connects ?e - elevator ?from ?to - floor)
    (at ?p - passenger ?f - floor)
    (riding ?p - passenger ?e - elevator)
    (load ?e - elevator ?n - level)
    (succ ?n ?m - level)
    (can-hold ?e - elevator ?n - level))
  (:functions
    (travel-cost ?e - elevator ?from ?to - floor)
    (total-cost))

  (:action travel
    :parameters (?e - elevator ?from ?to - floor)
    :precondition (and (lift-at ?e ?from) (connects ?e ?from ?to))
    :effect (and (not (lift-at ?e ?from)) (lift-at ?e ?to)
                 (increase (total-cost) (travel-cost ?e ?from ?to))))

  (:action board
    :parameters (?p - passenger ?e - elevator ?f - floor ?n ?m - level)
    :precondition (and (lift-at ?e ?f) (at ?p ?f) (load ?e ?n) (succ ?n ?m) (can-hold ?e ?m))
    :effect (and (not (at ?p ?f)) (riding ?p ?e) (not (load ?e ?n)) (load ?e ?m)))

  (:action leave
    :parameters (?p - passenger ?e - elevator ?f - floor ?n ?m - level)
    :precondition (and (lift-at ?e ?f) (riding ?p ?e) (load ?e ?m) (succ ?n ?m))
    :effect (and (not (riding ?p ?e)) (at ?p ?f) (not (load ?e ?m)) (load ?e ?n))))
