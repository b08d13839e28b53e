; Two routes from a to d (through b or through c): a plan that tries b first names an object it does not need.
(define (problem tiny-detour)
  (:domain tiny)
  (:objects a b c d - room bot - agent)
  (:init (at bot a) (door a b) (door b a) (door a c) (door c d) (free))
  (:goal (and (at bot d))))
