; A tiny test domain: put pigeons into holes, one pigeon a hole.
; n pigeons and n holes is easy; n+1 pigeons and n holes is unsolvable, and for
; large n no delete-relaxation heuristic notices, so the search runs out of time.
(define (domain pigeons)
  (:requirements :strips :typing)
  (:types pigeon hole)
  (:predicates (unplaced ?p - pigeon) (placed ?p - pigeon) (free ?h - hole) (in ?p - pigeon ?h - hole))
  (:action place
    :parameters (?p - pigeon ?h - hole)
    :precondition (and (unplaced ?p) (free ?h))
    :effect (and (in ?p ?h) (placed ?p) (not (unplaced ?p)) (not (free ?h)))))
