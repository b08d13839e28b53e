(define (domain depot-constants)
  (:requirements :strips :typing)
  (:types place truck parcel)
  (:constants depot - place)
  (:predicates (at ?x - (either truck parcel) ?p - place) (in ?c - parcel ?t - truck) (road ?a ?b - place))
  (:action drive
    :parameters (?t - truck ?a ?b - place)
    :precondition (and (at ?t ?a) (road ?a ?b))
    :effect (and (at ?t ?b) (not (at ?t ?a))))
  (:action load
    :parameters (?c - parcel ?t - truck ?p - place)
    :precondition (and (at ?c ?p) (at ?t ?p))
    :effect (and (in ?c ?t) (not (at ?c ?p))))
  (:action unload-at-depot
    :parameters (?c - parcel ?t - truck)
    :precondition (and (in ?c ?t) (at ?t depot))
    :effect (and (at ?c depot) (not (in ?c ?t)))))
