; A tiny hand-made domain for the graph tests: types, unary, binary, ternary and 0-ary predicates.
(define (domain tiny)
  (:requirements :strips :typing)
  (:types room item agent)
  (:predicates
    (at ?a - agent ?r - room)
    (in ?i - item ?r - room)
    (carrying ?a - agent ?i - item)
    (door ?from - room ?to - room)
    (between ?x - room ?y - room ?z - room)
    (lit ?r - room)
    (open ?r - room)
    (free))
  (:action move
    :parameters (?a - agent ?from - room ?to - room)
    :precondition (and (at ?a ?from) (door ?from ?to))
    :effect (and (at ?a ?to) (not (at ?a ?from))))
  (:action pick
    :parameters (?a - agent ?i - item ?r - room)
    :precondition (and (at ?a ?r) (in ?i ?r) (free))
    :effect (and (carrying ?a ?i) (not (in ?i ?r)) (not (free))))
  (:action drop
    :parameters (?a - agent ?i - item ?r - room)
    :precondition (and (at ?a ?r) (carrying ?a ?i))
    :effect (and (in ?i ?r) (free) (not (carrying ?a ?i))))
  (:action light
    :parameters (?a - agent ?r - room)
    :precondition (at ?a ?r)
    :effect (lit ?r)))
