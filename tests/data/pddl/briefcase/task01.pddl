; Two objects at home, wanted at the office and the shop; the briefcase ends at home.
(define (problem briefcase-01)
  (:domain briefcase)
  (:objects home office shop - location
            paper pen - portable)
  (:init (at-b home) (at paper home) (at pen home))
  (:goal (and (at paper office) (at pen shop) (at-b home)
              (not (in paper)) (not (in pen)))))
