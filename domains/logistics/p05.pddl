(define (problem logistics-p05)
  (:domain logistics)
  (:objects
    city1 - city apt1 - airport truck1 - truck pos1-1 - location pos1-2 - location
    city2 - city apt2 - airport truck2 - truck pos2-1 - location pos2-2 - location
    city3 - city apt3 - airport truck3 - truck pos3-1 - location pos3-2 - location
    city4 - city apt4 - airport truck4 - truck pos4-1 - location pos4-2 - location
    city5 - city apt5 - airport truck5 - truck pos5-1 - location pos5-2 - location
    plane1 - airplane
    plane2 - airplane
    pkg1 - package
    pkg2 - package
    pkg3 - package
    pkg4 - package
    pkg5 - package
    pkg6 - package
    pkg7 - package
    pkg8 - package
    pkg9 - package
    pkg10 - package)
  (:init
    (in-city apt1 city1)
    (in-city pos1-1 city1)
    (in-city pos1-2 city1)
    (at truck1 pos1-1)
    (in-city apt2 city2)
    (in-city pos2-1 city2)
    (in-city pos2-2 city2)
    (at truck2 pos2-1)
    (in-city apt3 city3)
    (in-city pos3-1 city3)
    (in-city pos3-2 city3)
    (at truck3 pos3-1)
    (in-city apt4 city4)
    (in-city pos4-1 city4)
    (in-city pos4-2 city4)
    (at truck4 apt4)
    (in-city apt5 city5)
    (in-city pos5-1 city5)
    (in-city pos5-2 city5)
    (at truck5 pos5-2)
    (at plane1 apt4)
    (at plane2 apt2)
    (at pkg1 apt2)
    (at pkg2 pos5-2)
    (at pkg3 apt5)
    (at pkg4 pos3-2)
    (at pkg5 pos3-1)
    (at pkg6 pos5-1)
    (at pkg7 pos1-2)
    (at pkg8 apt3)
    (at pkg9 apt4)
    (at pkg10 apt1))
  (:goal (and
    (at pkg1 apt3)
    (at pkg2 apt2)
    (at pkg3 pos5-1)
    (at pkg4 pos3-1)
    (at pkg5 pos1-2)
    (at pkg6 apt5)
    (at pkg7 pos4-1)
    (at pkg8 pos2-1)
    (at pkg9 pos1-1)
    (at pkg10 pos1-2))))
