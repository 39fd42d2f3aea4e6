(define (problem visitall-p01)
  (:domain visitall)
  (:objects
    c0-0 c1-0
    c0-1 c1-1 - cell)
  (:init
    (robot-at c0-1) (visited c0-1)
    (adjacent c0-0 c1-0) (adjacent c1-0 c0-0)
    (adjacent c0-0 c0-1) (adjacent c0-1 c0-0)
    (adjacent c1-0 c1-1) (adjacent c1-1 c1-0)
    (adjacent c0-1 c1-1) (adjacent c1-1 c0-1))
  (:goal (and
    (visited c0-0)
    (visited c1-0)
    (visited c0-1)
    (visited c1-1))))
