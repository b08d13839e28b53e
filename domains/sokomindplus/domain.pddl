;; SokoMindPlus: push-only Sokoban on a grid of pos cells, no orientation state.
;; (dirTo a b) reads 'a is the neighbour of b in direction dir'. A cell with the robot stays posEmpty;
;; a cell with a box is not posEmpty. Walls are pos objects without adjacency or posEmpty.
(define (domain sokomindplus)
  (:requirements :strips :typing)
  (:types obj robot pos)
  (:predicates
    (rAt ?r - robot ?p - pos)
    (oAt ?o - obj ?p - pos)
    (upTo ?p1 - pos ?p2 - pos)
    (downTo ?p1 - pos ?p2 - pos)
    (leftTo ?p1 - pos ?p2 - pos)
    (rightTo ?p1 - pos ?p2 - pos)
    (isBox ?o - obj)
    (posEmpty ?p - pos))

  ;; step from ?p1 to the empty neighbour ?p2 in direction up
  (:action MoveForwardWhenUp
    :parameters (?r - robot ?p1 - pos ?p2 - pos)
    :precondition (and (rAt ?r ?p1) (upTo ?p2 ?p1) (posEmpty ?p2))
    :effect (and (not (rAt ?r ?p1)) (rAt ?r ?p2)))

  ;; step from ?p1 to the empty neighbour ?p2 in direction down
  (:action MoveForwardWhenDown
    :parameters (?r - robot ?p1 - pos ?p2 - pos)
    :precondition (and (rAt ?r ?p1) (downTo ?p2 ?p1) (posEmpty ?p2))
    :effect (and (not (rAt ?r ?p1)) (rAt ?r ?p2)))

  ;; step from ?p1 to the empty neighbour ?p2 in direction left
  (:action MoveForwardWhenLeft
    :parameters (?r - robot ?p1 - pos ?p2 - pos)
    :precondition (and (rAt ?r ?p1) (leftTo ?p2 ?p1) (posEmpty ?p2))
    :effect (and (not (rAt ?r ?p1)) (rAt ?r ?p2)))

  ;; step from ?p1 to the empty neighbour ?p2 in direction right
  (:action MoveForwardWhenRight
    :parameters (?r - robot ?p1 - pos ?p2 - pos)
    :precondition (and (rAt ?r ?p1) (rightTo ?p2 ?p1) (posEmpty ?p2))
    :effect (and (not (rAt ?r ?p1)) (rAt ?r ?p2)))

  ;; the box ?o on ?p2 ahead moves on to the empty ?p3 and the robot follows onto ?p2
  (:action PushBoxWhenUp
    :parameters (?r - robot ?o - obj ?p1 - pos ?p2 - pos ?p3 - pos)
    :precondition (and (rAt ?r ?p1) (isBox ?o) (oAt ?o ?p2)
                       (upTo ?p2 ?p1) (upTo ?p3 ?p2) (posEmpty ?p3))
    :effect (and (not (rAt ?r ?p1)) (rAt ?r ?p2)
                 (not (oAt ?o ?p2)) (oAt ?o ?p3)
                 (posEmpty ?p2) (not (posEmpty ?p3))))

  ;; the box ?o on ?p2 ahead moves on to the empty ?p3 and the robot follows onto ?p2
  (:action PushBoxWhenDown
    :parameters (?r - robot ?o - obj ?p1 - pos ?p2 - pos ?p3 - pos)
    :precondition (and (rAt ?r ?p1) (isBox ?o) (oAt ?o ?p2)
                       (downTo ?p2 ?p1) (downTo ?p3 ?p2) (posEmpty ?p3))
    :effect (and (not (rAt ?r ?p1)) (rAt ?r ?p2)
                 (not (oAt ?o ?p2)) (oAt ?o ?p3)
                 (posEmpty ?p2) (not (posEmpty ?p3))))

  ;; the box ?o on ?p2 ahead moves on to the empty ?p3 and the robot follows onto ?p2
  (:action PushBoxWhenLeft
    :parameters (?r - robot ?o - obj ?p1 - pos ?p2 - pos ?p3 - pos)
    :precondition (and (rAt ?r ?p1) (isBox ?o) (oAt ?o ?p2)
                       (leftTo ?p2 ?p1) (leftTo ?p3 ?p2) (posEmpty ?p3))
    :effect (and (not (rAt ?r ?p1)) (rAt ?r ?p2)
                 (not (oAt ?o ?p2)) (oAt ?o ?p3)
                 (posEmpty ?p2) (not (posEmpty ?p3))))

  ;; the box ?o on ?p2 ahead moves on to the empty ?p3 and the robot follows onto ?p2
  (:action PushBoxWhenRight
    :parameters (?r - robot ?o - obj ?p1 - pos ?p2 - pos ?p3 - pos)
    :precondition (and (rAt ?r ?p1) (isBox ?o) (oAt ?o ?p2)
                       (rightTo ?p2 ?p1) (rightTo ?p3 ?p2) (posEmpty ?p3))
    :effect (and (not (rAt ?r ?p1)) (rAt ?r ?p2)
                 (not (oAt ?o ?p2)) (oAt ?o ?p3)
                 (posEmpty ?p2) (not (posEmpty ?p3))))
)
