(define (problem briefcase-p02)
  (:domain briefcase)
  (:objects place0 place1 place2 place3 - location
    item1 item2 item3 item4 - portable)
  (:init
    (is-at place0)
    (at item1 place1)
    (at item2 place1) (small item2)
    (at item3 place0) (small item3)
    (at item4 place1) (small item4))
  (:goal (and
    (at item1 place0)
    (at item2 place0)
    (at item3 place1)
    (at item4 place0)
    (forall (?x - portable) (not (in ?x))))))
