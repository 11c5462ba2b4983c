; Row r1 holds l1, l2, l3; row r2 holds l3, l4. Wanted: l1, l2, l4 on and l3 off, from l3 on.
(define (problem lights-01)
  (:domain lights)
  (:objects l1 l2 l3 l4 - light r1 r2 - row)
  (:init (on l3) (in-row l1 r1) (in-row l2 r1) (in-row l3 r1) (in-row l3 r2) (in-row l4 r2))
  (:goal (and (on l1) (on l2) (on l4) (not (on l3)))))
