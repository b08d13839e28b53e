;; MazeNamo: Maze Navigation Among Movable Obstacles (iflax-tools).
;; A robot on a grid of cells turns, steps forward, pushes boxes, and picks up and places light boxes.
;; Walls are obstacles without isMoveable; their cells are never posEmpty. The robot's own cell is posEmpty.
;; (upTo a b): cell a is directly above b; likewise downTo, leftTo, rightTo. Each action family comes in
;; four variants, one per heading of the robot; ?p1 is the robot's cell and ?p2 the cell in front of it.
;; Light boxes stack only on heavy boxes, one high. Action names and parameter orders follow the
;; published Flax benchmark, so plans are interchangeable with it.
(define (domain mazenamo)
  (:requirements :strips :typing)
  (:types obstacle robot pos)
  (:predicates
    (upon ?o1 ?o2 - obstacle)
    (onGround ?o - obstacle)
    (clear ?o - obstacle)
    (holding ?r - robot ?o - obstacle)
    (handempty)
    (dirIsUp ?r - robot)
    (dirIsDown ?r - robot)
    (dirIsLeft ?r - robot)
    (dirIsRight ?r - robot)
    (rAt ?r - robot ?p - pos)
    (oAt ?o - obstacle ?p - pos)
    (upTo ?p1 ?p2 - pos)
    (downTo ?p1 ?p2 - pos)
    (leftTo ?p1 ?p2 - pos)
    (rightTo ?p1 ?p2 - pos)
    (isHeavy ?o - obstacle)
    (isLight ?o - obstacle)
    (isMoveable ?o - obstacle)
    (posEmpty ?p - pos))

  ;; turn 90 degrees counter-clockwise
  (:action TurnLeftWhenUp
    :parameters (?r - robot)
    :precondition (and (dirIsUp ?r))
    :effect (and (dirIsLeft ?r) (not (dirIsUp ?r))))
  (:action TurnLeftWhenDown
    :parameters (?r - robot)
    :precondition (and (dirIsDown ?r))
    :effect (and (dirIsRight ?r) (not (dirIsDown ?r))))
  (:action TurnLeftWhenLeft
    :parameters (?r - robot)
    :precondition (and (dirIsLeft ?r))
    :effect (and (dirIsDown ?r) (not (dirIsLeft ?r))))
  (:action TurnLeftWhenRight
    :parameters (?r - robot)
    :precondition (and (dirIsRight ?r))
    :effect (and (dirIsUp ?r) (not (dirIsRight ?r))))

  ;; turn 90 degrees clockwise
  (:action TurnRightWhenUp
    :parameters (?r - robot)
    :precondition (and (dirIsUp ?r))
    :effect (and (dirIsRight ?r) (not (dirIsUp ?r))))
  (:action TurnRightWhenDown
    :parameters (?r - robot)
    :precondition (and (dirIsDown ?r))
    :effect (and (dirIsLeft ?r) (not (dirIsDown ?r))))
  (:action TurnRightWhenLeft
    :parameters (?r - robot)
    :precondition (and (dirIsLeft ?r))
    :effect (and (dirIsUp ?r) (not (dirIsLeft ?r))))
  (:action TurnRightWhenRight
    :parameters (?r - robot)
    :precondition (and (dirIsRight ?r))
    :effect (and (dirIsDown ?r) (not (dirIsRight ?r))))

  ;; step into the free cell in front (?p2); allowed while holding a box
  (:action MoveForwardWhenUp
    :parameters (?r - robot ?p1 ?p2 - pos)
    :precondition (and (dirIsUp ?r) (rAt ?r ?p1) (upTo ?p2 ?p1) (posEmpty ?p2))
    :effect (and (rAt ?r ?p2) (not (rAt ?r ?p1))))
  (:action MoveForwardWhenDown
    :parameters (?r - robot ?p1 ?p2 - pos)
    :precondition (and (dirIsDown ?r) (rAt ?r ?p1) (downTo ?p2 ?p1) (posEmpty ?p2))
    :effect (and (rAt ?r ?p2) (not (rAt ?r ?p1))))
  (:action MoveForwardWhenLeft
    :parameters (?r - robot ?p1 ?p2 - pos)
    :precondition (and (dirIsLeft ?r) (rAt ?r ?p1) (leftTo ?p2 ?p1) (posEmpty ?p2))
    :effect (and (rAt ?r ?p2) (not (rAt ?r ?p1))))
  (:action MoveForwardWhenRight
    :parameters (?r - robot ?p1 ?p2 - pos)
    :precondition (and (dirIsRight ?r) (rAt ?r ?p1) (rightTo ?p2 ?p1) (posEmpty ?p2))
    :effect (and (rAt ?r ?p2) (not (rAt ?r ?p1))))

  ;; push the box in front (?p2) one cell on (?p3) and follow it
  (:action PushObstacleWhenUp
    :parameters (?r - robot ?o - obstacle ?p1 ?p2 ?p3 - pos)
    :precondition (and (dirIsUp ?r) (handempty) (rAt ?r ?p1) (upTo ?p2 ?p1) (upTo ?p3 ?p2) (oAt ?o ?p2) (isMoveable ?o) (onGround ?o) (clear ?o) (posEmpty ?p3))
    :effect (and (rAt ?r ?p2) (not (rAt ?r ?p1)) (oAt ?o ?p3) (not (oAt ?o ?p2)) (posEmpty ?p2) (not (posEmpty ?p3))))
  (:action PushObstacleWhenDown
    :parameters (?r - robot ?o - obstacle ?p1 ?p2 ?p3 - pos)
    :precondition (and (dirIsDown ?r) (handempty) (rAt ?r ?p1) (downTo ?p2 ?p1) (downTo ?p3 ?p2) (oAt ?o ?p2) (isMoveable ?o) (onGround ?o) (clear ?o) (posEmpty ?p3))
    :effect (and (rAt ?r ?p2) (not (rAt ?r ?p1)) (oAt ?o ?p3) (not (oAt ?o ?p2)) (posEmpty ?p2) (not (posEmpty ?p3))))
  (:action PushObstacleWhenLeft
    :parameters (?r - robot ?o - obstacle ?p1 ?p2 ?p3 - pos)
    :precondition (and (dirIsLeft ?r) (handempty) (rAt ?r ?p1) (leftTo ?p2 ?p1) (leftTo ?p3 ?p2) (oAt ?o ?p2) (isMoveable ?o) (onGround ?o) (clear ?o) (posEmpty ?p3))
    :effect (and (rAt ?r ?p2) (not (rAt ?r ?p1)) (oAt ?o ?p3) (not (oAt ?o ?p2)) (posEmpty ?p2) (not (posEmpty ?p3))))
  (:action PushObstacleWhenRight
    :parameters (?r - robot ?o - obstacle ?p1 ?p2 ?p3 - pos)
    :precondition (and (dirIsRight ?r) (handempty) (rAt ?r ?p1) (rightTo ?p2 ?p1) (rightTo ?p3 ?p2) (oAt ?o ?p2) (isMoveable ?o) (onGround ?o) (clear ?o) (posEmpty ?p3))
    :effect (and (rAt ?r ?p2) (not (rAt ?r ?p1)) (oAt ?o ?p3) (not (oAt ?o ?p2)) (posEmpty ?p2) (not (posEmpty ?p3))))

  ;; lift a light box standing on the ground in front
  (:action PickUpFromGroundWhenUp
    :parameters (?r - robot ?o - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsUp ?r) (handempty) (rAt ?r ?p1) (upTo ?p2 ?p1) (oAt ?o ?p2) (isMoveable ?o) (isLight ?o) (onGround ?o) (clear ?o))
    :effect (and (holding ?r ?o) (not (handempty)) (not (oAt ?o ?p2)) (not (onGround ?o)) (posEmpty ?p2)))
  (:action PickUpFromGroundWhenDown
    :parameters (?r - robot ?o - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsDown ?r) (handempty) (rAt ?r ?p1) (downTo ?p2 ?p1) (oAt ?o ?p2) (isMoveable ?o) (isLight ?o) (onGround ?o) (clear ?o))
    :effect (and (holding ?r ?o) (not (handempty)) (not (oAt ?o ?p2)) (not (onGround ?o)) (posEmpty ?p2)))
  (:action PickUpFromGroundWhenLeft
    :parameters (?r - robot ?o - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsLeft ?r) (handempty) (rAt ?r ?p1) (leftTo ?p2 ?p1) (oAt ?o ?p2) (isMoveable ?o) (isLight ?o) (onGround ?o) (clear ?o))
    :effect (and (holding ?r ?o) (not (handempty)) (not (oAt ?o ?p2)) (not (onGround ?o)) (posEmpty ?p2)))
  (:action PickUpFromGroundWhenRight
    :parameters (?r - robot ?o - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsRight ?r) (handempty) (rAt ?r ?p1) (rightTo ?p2 ?p1) (oAt ?o ?p2) (isMoveable ?o) (isLight ?o) (onGround ?o) (clear ?o))
    :effect (and (holding ?r ?o) (not (handempty)) (not (oAt ?o ?p2)) (not (onGround ?o)) (posEmpty ?p2)))

  ;; lift a light box ?o1 off the obstacle ?o2 in front (the cell stays occupied by ?o2)
  (:action PickUpFromObstacleWhenUp
    :parameters (?r - robot ?o1 ?o2 - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsUp ?r) (handempty) (rAt ?r ?p1) (upTo ?p2 ?p1) (oAt ?o1 ?p2) (oAt ?o2 ?p2) (upon ?o1 ?o2) (isMoveable ?o1) (isLight ?o1) (clear ?o1))
    :effect (and (holding ?r ?o1) (not (handempty)) (not (oAt ?o1 ?p2)) (not (upon ?o1 ?o2)) (clear ?o2)))
  (:action PickUpFromObstacleWhenDown
    :parameters (?r - robot ?o1 ?o2 - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsDown ?r) (handempty) (rAt ?r ?p1) (downTo ?p2 ?p1) (oAt ?o1 ?p2) (oAt ?o2 ?p2) (upon ?o1 ?o2) (isMoveable ?o1) (isLight ?o1) (clear ?o1))
    :effect (and (holding ?r ?o1) (not (handempty)) (not (oAt ?o1 ?p2)) (not (upon ?o1 ?o2)) (clear ?o2)))
  (:action PickUpFromObstacleWhenLeft
    :parameters (?r - robot ?o1 ?o2 - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsLeft ?r) (handempty) (rAt ?r ?p1) (leftTo ?p2 ?p1) (oAt ?o1 ?p2) (oAt ?o2 ?p2) (upon ?o1 ?o2) (isMoveable ?o1) (isLight ?o1) (clear ?o1))
    :effect (and (holding ?r ?o1) (not (handempty)) (not (oAt ?o1 ?p2)) (not (upon ?o1 ?o2)) (clear ?o2)))
  (:action PickUpFromObstacleWhenRight
    :parameters (?r - robot ?o1 ?o2 - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsRight ?r) (handempty) (rAt ?r ?p1) (rightTo ?p2 ?p1) (oAt ?o1 ?p2) (oAt ?o2 ?p2) (upon ?o1 ?o2) (isMoveable ?o1) (isLight ?o1) (clear ?o1))
    :effect (and (holding ?r ?o1) (not (handempty)) (not (oAt ?o1 ?p2)) (not (upon ?o1 ?o2)) (clear ?o2)))

  ;; put the held box down on the free cell in front
  (:action PlaceOnGroundWhenUp
    :parameters (?r - robot ?o - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsUp ?r) (holding ?r ?o) (rAt ?r ?p1) (upTo ?p2 ?p1) (posEmpty ?p2))
    :effect (and (handempty) (not (holding ?r ?o)) (oAt ?o ?p2) (onGround ?o) (not (posEmpty ?p2))))
  (:action PlaceOnGroundWhenDown
    :parameters (?r - robot ?o - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsDown ?r) (holding ?r ?o) (rAt ?r ?p1) (downTo ?p2 ?p1) (posEmpty ?p2))
    :effect (and (handempty) (not (holding ?r ?o)) (oAt ?o ?p2) (onGround ?o) (not (posEmpty ?p2))))
  (:action PlaceOnGroundWhenLeft
    :parameters (?r - robot ?o - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsLeft ?r) (holding ?r ?o) (rAt ?r ?p1) (leftTo ?p2 ?p1) (posEmpty ?p2))
    :effect (and (handempty) (not (holding ?r ?o)) (oAt ?o ?p2) (onGround ?o) (not (posEmpty ?p2))))
  (:action PlaceOnGroundWhenRight
    :parameters (?r - robot ?o - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsRight ?r) (holding ?r ?o) (rAt ?r ?p1) (rightTo ?p2 ?p1) (posEmpty ?p2))
    :effect (and (handempty) (not (holding ?r ?o)) (oAt ?o ?p2) (onGround ?o) (not (posEmpty ?p2))))

  ;; stack the held box ?o1 on the clear heavy box ?o2 in front (one high: ?o1 is light, ?o2 heavy)
  (:action PlaceOnObstacleWhenUp
    :parameters (?r - robot ?o1 ?o2 - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsUp ?r) (holding ?r ?o1) (rAt ?r ?p1) (upTo ?p2 ?p1) (oAt ?o2 ?p2) (isHeavy ?o2) (clear ?o2))
    :effect (and (handempty) (not (holding ?r ?o1)) (oAt ?o1 ?p2) (upon ?o1 ?o2) (not (clear ?o2))))
  (:action PlaceOnObstacleWhenDown
    :parameters (?r - robot ?o1 ?o2 - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsDown ?r) (holding ?r ?o1) (rAt ?r ?p1) (downTo ?p2 ?p1) (oAt ?o2 ?p2) (isHeavy ?o2) (clear ?o2))
    :effect (and (handempty) (not (holding ?r ?o1)) (oAt ?o1 ?p2) (upon ?o1 ?o2) (not (clear ?o2))))
  (:action PlaceOnObstacleWhenLeft
    :parameters (?r - robot ?o1 ?o2 - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsLeft ?r) (holding ?r ?o1) (rAt ?r ?p1) (leftTo ?p2 ?p1) (oAt ?o2 ?p2) (isHeavy ?o2) (clear ?o2))
    :effect (and (handempty) (not (holding ?r ?o1)) (oAt ?o1 ?p2) (upon ?o1 ?o2) (not (clear ?o2))))
  (:action PlaceOnObstacleWhenRight
    :parameters (?r - robot ?o1 ?o2 - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsRight ?r) (holding ?r ?o1) (rAt ?r ?p1) (rightTo ?p2 ?p1) (oAt ?o2 ?p2) (isHeavy ?o2) (clear ?o2))
    :effect (and (handempty) (not (holding ?r ?o1)) (oAt ?o1 ?p2) (upon ?o1 ?o2) (not (clear ?o2))))
)
