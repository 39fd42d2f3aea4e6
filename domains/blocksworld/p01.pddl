(define (problem blocksworld-p01)
  (:domain blocksworld)
  (:objects b1 b2)
  (:init
    (handempty)
    (ontable b2)
    (clear b2)
    (ontable b1)
    (clear b1))
  (:goal (and
    (on b2 b1))))
