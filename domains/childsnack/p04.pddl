(define (problem childsnack-p04)
  (:domain childsnack)
  (:objects
    child1 child2 child3 child4 child5 child6 child7 child8 - child
    bread1 bread2 bread3 bread4 bread5 bread6 bread7 bread8 - bread
    filling1 filling2 filling3 filling4 filling5 filling6 filling7 filling8 - filling
    sandwich1 sandwich2 sandwich3 sandwich4 sandwich5 sandwich6 sandwich7 sandwich8 - sandwich
    tray1 tray2 - tray
    table1 table2 - place)
  (:init
    (bread-in-kitchen bread1) (filling-in-kitchen filling1) (unmade sandwich1)
    (bread-in-kitchen bread2) (filling-in-kitchen filling2) (unmade sandwich2)
    (bread-in-kitchen bread3) (filling-in-kitchen filling3) (unmade sandwich3)
    (bread-in-kitchen bread4) (filling-in-kitchen filling4) (unmade sandwich4)
    (bread-in-kitchen bread5) (filling-in-kitchen filling5) (unmade sandwich5)
    (bread-in-kitchen bread6) (filling-in-kitchen filling6) (unmade sandwich6)
    (bread-in-kitchen bread7) (filling-in-kitchen filling7) (unmade sandwich7)
    (bread-in-kitchen bread8) (filling-in-kitchen filling8) (unmade sandwich8)
    (gluten-free-bread bread8) (gluten-free-filling filling3)
    (gluten-free-bread bread1) (gluten-free-filling filling5)
    (gluten-free-bread bread4) (gluten-free-filling filling7)
    (gluten-free-bread bread3) (gluten-free-filling filling1)
    (gluten-free-bread bread6) (gluten-free-filling filling6)
    (tray-at tray1 kitchen)
    (tray-at tray2 kitchen)
    (allergic child1) (waiting child1 table2)
    (allergic child2) (waiting child2 table2)
    (not-allergic child3) (waiting child3 table1)
    (not-allergic child4) (waiting child4 table1)
    (not-allergic child5) (waiting child5 table1)
    (allergic child6) (waiting child6 table1)
    (allergic child7) (waiting child7 table2)
    (allergic child8) (waiting child8 table2))
  (:goal (and
    (served child1)
    (served child2)
    (served child3)
    (served child4)
    (served child5)
    (served child6)
    (served child7)
    (served child8))))
