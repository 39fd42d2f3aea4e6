(define (problem childsnack-p03)
  (:domain childsnack)
  (:objects
    child1 child2 child3 child4 child5 child6 - child
    bread1 bread2 bread3 bread4 bread5 bread6 - bread
    filling1 filling2 filling3 filling4 filling5 filling6 - filling
    sandwich1 sandwich2 sandwich3 sandwich4 sandwich5 sandwich6 - sandwich
    tray1 - tray
    table1 table2 - place)
  (:init
    (bread-in-kitchen bread1) (filling-in-kitchen filling1) (unmade sandwich1)
    (bread-in-kitchen bread2) (filling-in-kitchen filling2) (unmade sandwich2)
    (bread-in-kitchen bread3) (filling-in-kitchen filling3) (unmade sandwich3)
    (bread-in-kitchen bread4) (filling-in-kitchen filling4) (unmade sandwich4)
    (bread-in-kitchen bread5) (filling-in-kitchen filling5) (unmade sandwich5)
    (bread-in-kitchen bread6) (filling-in-kitchen filling6) (unmade sandwich6)
    (gluten-free-bread bread2) (gluten-free-filling filling1)
    (tray-at tray1 kitchen)
    (not-allergic child1) (waiting child1 table2)
    (not-allergic child2) (waiting child2 table1)
    (allergic child3) (waiting child3 table1)
    (not-allergic child4) (waiting child4 table2)
    (not-allergic child5) (waiting child5 table2)
    (not-allergic child6) (waiting child6 table1))
  (:goal (and
    (served child1)
    (served child2)
    (served child3)
    (served child4)
    (served child5)
    (served child6))))
