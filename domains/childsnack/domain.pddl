; Resource-tight assembly: sandwiches are made in the kitchen from one bread and one filling,
; put on a tray, carried to the tables and served to waiting children. Allergic children need
; a gluten-free sandwich, made from gluten-free bread and filling only; the problems hold just
; enough of those, so spending one on another child leaves no plan.
(define (domain childsnack)
  (:requirements :typing)
  (:types child bread filling sandwich tray place)
  (:constants kitchen - place)
  (:predicates
    (bread-in-kitchen ?b - bread)
    (filling-in-kitchen ?f - filling)
    (gluten-free-bread ?b - bread)
    (gluten-free-filling ?f - filling)
    (allergic ?c - child)
    (not-allergic ?c - child)
    (waiting ?c - child ?p - place)
    (served ?c - child)
    (unmade ?s - sandwich)
    (sandwich-in-kitchen ?s - sandwich)
    (gluten-free ?s - sandwich)
    (on-tray ?s - sandwich ?t - tray)
    (tray-at ?t - tray ?p - place))

  (:action make-gluten-free
    :parameters (?s - sandwich ?b - bread ?f - filling)
    :precondition (and (unmade ?s) (bread-in-kitchen ?b) (filling-in-kitchen ?f)
                       (gluten-free-bread ?b) (gluten-free-filling ?f))
    :effect (and (not (unmade ?s)) (sandwich-in-kitchen ?s) (gluten-free ?s)
                 (not (bread-in-kitchen ?b)) (not (filling-in-kitchen ?f))))

  (:action make
    :parameters (?s - sandwich ?b - bread ?f - filling)
    :precondition (and (unmade ?s) (bread-in-kitchen ?b) (filling-in-kitchen ?f))
    :effect (and (not (unmade ?s)) (sandwich-in-kitchen ?s)
                 (not (bread-in-kitchen ?b)) (not (filling-in-kitchen ?f))))

  (:action put-on-tray
    :parameters (?s - sandwich ?t - tray)
    :precondition (and (sandwich-in-kitchen ?s) (tray-at ?t kitchen))
    :effect (and (not (sandwich-in-kitchen ?s)) (on-tray ?s ?t)))

  (:action carry-tray
    :parameters (?t - tray ?from ?to - place)
    :precondition (tray-at ?t ?from)
    :effect (and (not (tray-at ?t ?from)) (tray-at ?t ?to)))

  (:action serve-allergic
    :parameters (?s - sandwich ?c - child ?t - tray ?p - place)
    :precondition (and (allergic ?c) (gluten-free ?s) (on-tray ?s ?t) (waiting ?c ?p)
                       (tray-at ?t ?p))
    :effect (and (not (on-tray ?s ?t)) (served ?c)))

  (:action serve
    :parameters (?s - sandwich ?c - child ?t - tray ?p - place)
    :precondition (and (not-allergic ?c) (on-tray ?s ?t) (waiting ?c ?p) (tray-at ?t ?p))
    :effect (and (not (on-tray ?s ?t)) (served ?c))))
