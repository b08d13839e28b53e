(define (domain lights-negative)
  (:requirements :strips :typing :negative-preconditions)
  (:types switch lamp)
  (:predicates (on ?l - lamp) (wired ?s - switch ?l - lamp) (pressed ?s - switch))
  (:action press
    :parameters (?s - switch ?l - lamp)
    :precondition (and (wired ?s ?l) (not (pressed ?s)) (not (on ?l)))
    :effect (and (pressed ?s) (on ?l)))
  (:action release
    :parameters (?s - switch ?l - lamp)
    :precondition (and (wired ?s ?l) (pressed ?s) (on ?l))
    :effect (and (not (pressed ?s)) (not (on ?l)))))
