(define (problem briefcase-p01)
  (:domain briefcase)
  (:objects place0 place1 place2 - location
    item1 item2 - portable)
  (:init
    (is-at place0)
    (at item1 place1) (small item1)
    (at item2 place1) (small item2))
  (:goal (and
    (at item1 place2)
    (at item2 place2)
    (forall (?x - portable) (not (in ?x))))))
