(define (problem childsnack-p01)
  (:domain childsnack)
  (:objects
    child1 child2 - child
    bread1 bread2 - bread
    filling1 filling2 - filling
    sandwich1 sandwich2 - sandwich
    tray1 - tray
    table1 - place)
  (:init
    (bread-in-kitchen bread1) (filling-in-kitchen filling1) (unmade sandwich1)
    (bread-in-kitchen bread2) (filling-in-kitchen filling2) (unmade sandwich2)
    (gluten-free-bread bread1) (gluten-free-filling filling2)
    (tray-at tray1 kitchen)
    (not-allergic child1) (waiting child1 table1)
    (allergic child2) (waiting child2 table1))
  (:goal (and
    (served child1)
    (served child2))))
