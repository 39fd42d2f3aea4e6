(define (problem logistics-p01)
  (:domain logistics)
  (:objects
    city1 - city apt1 - airport truck1 - truck pos1-1 - location pos1-2 - location
    city2 - city apt2 - airport truck2 - truck pos2-1 - location pos2-2 - location
    plane1 - airplane
    pkg1 - package
    pkg2 - package)
  (:init
    (in-city apt1 city1)
    (in-city pos1-1 city1)
    (in-city pos1-2 city1)
    (at truck1 pos1-1)
    (in-city apt2 city2)
    (in-city pos2-1 city2)
    (in-city pos2-2 city2)
    (at truck2 pos2-2)
    (at plane1 apt1)
    (at pkg1 pos1-1)
    (at pkg2 pos1-1))
  (:goal (and
    (at pkg1 pos2-1)
    (at pkg2 apt1))))
