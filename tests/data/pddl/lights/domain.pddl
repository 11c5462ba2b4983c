; Lights that toggle: negative conditions in conditional effects (when (not (on ?l)) ...), and a
; switch that toggles a whole row at once (forall + when).
(define (domain lights)
  (:requirements :strips :typing :conditional-effects :negative-preconditions)
  (:types light row)
  (:predicates (on ?l - light) (in-row ?l - light ?r - row))
  (:action toggle
    :parameters (?l - light)
    :precondition (and)
    :effect (and (when (on ?l) (not (on ?l)))
                 (when (not (on ?l)) (on ?l))))
  (:action toggle-row
    :parameters (?r - row)
    :precondition (and)
    :effect (forall (?l - light)
              (and (when (and (in-row ?l ?r) (on ?l)) (not (on ?l)))
                   (when (and (in-row ?l ?r) (not (on ?l))) (on ?l))))))
