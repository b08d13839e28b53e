;; Containers: MazeNamo with more logical constraints (iflax-tools), after the iFlax paper's deployment study.
;; A robot on a grid of cells turns, steps forward, pushes heavy boxes, and picks up and places tall and short
;; containers and bottles. Walls are obstacles without isMoveable; their cells are never posEmpty. The robot's
;; own cell is posEmpty. The constraints beyond MazeNamo:
;;   (1) containers go on the ground only; bottles go on the ground or on a support (a heavy box or a container);
;;   (2) the robot stands to pick up a tall object (a tall container) and (3) sits to pick up a short one
;;       standing on the ground (a short container, a bottle); a bottle on a support is picked up standing;
;;   (4) it stands to step forward and to push; it turns, places and changes posture in either posture.
;; Each action family comes in four variants, one per heading; ?p1 is the robot's cell and ?p2 the cell in front.
;; Names follow MazeNamo's, so a MazeNamo-trained scorer's edge vocabulary carries over (see transfer.json).
(define (domain containers)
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
    (isMoveable ?o - obstacle)
    (isContainer ?o - obstacle)
    (isBottle ?o - obstacle)
    (isTall ?o - obstacle)
    (isShort ?o - obstacle)
    (isSupport ?o - obstacle)
    (standing ?r - robot)
    (sitting ?r - robot)
    (posEmpty ?p - pos))

  ;; posture
  (:action SitDown
    :parameters (?r - robot)
    :precondition (and (standing ?r))
    :effect (and (sitting ?r) (not (standing ?r))))
  (:action StandUp
    :parameters (?r - robot)
    :precondition (and (sitting ?r))
    :effect (and (standing ?r) (not (sitting ?r))))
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

  ;; step into the free cell in front (?p2), standing; allowed while holding
  (:action MoveForwardWhenUp
    :parameters (?r - robot ?p1 ?p2 - pos)
    :precondition (and (dirIsUp ?r) (standing ?r) (rAt ?r ?p1) (upTo ?p2 ?p1) (posEmpty ?p2))
    :effect (and (rAt ?r ?p2) (not (rAt ?r ?p1))))
  (:action MoveForwardWhenDown
    :parameters (?r - robot ?p1 ?p2 - pos)
    :precondition (and (dirIsDown ?r) (standing ?r) (rAt ?r ?p1) (downTo ?p2 ?p1) (posEmpty ?p2))
    :effect (and (rAt ?r ?p2) (not (rAt ?r ?p1))))
  (:action MoveForwardWhenLeft
    :parameters (?r - robot ?p1 ?p2 - pos)
    :precondition (and (dirIsLeft ?r) (standing ?r) (rAt ?r ?p1) (leftTo ?p2 ?p1) (posEmpty ?p2))
    :effect (and (rAt ?r ?p2) (not (rAt ?r ?p1))))
  (:action MoveForwardWhenRight
    :parameters (?r - robot ?p1 ?p2 - pos)
    :precondition (and (dirIsRight ?r) (standing ?r) (rAt ?r ?p1) (rightTo ?p2 ?p1) (posEmpty ?p2))
    :effect (and (rAt ?r ?p2) (not (rAt ?r ?p1))))

  ;; push the heavy box in front (?p2) one cell on (?p3) and follow it, standing, hands empty
  (:action PushObstacleWhenUp
    :parameters (?r - robot ?o - obstacle ?p1 ?p2 ?p3 - pos)
    :precondition (and (dirIsUp ?r) (standing ?r) (handempty) (rAt ?r ?p1) (upTo ?p2 ?p1) (upTo ?p3 ?p2) (oAt ?o ?p2) (isHeavy ?o) (isMoveable ?o) (onGround ?o) (clear ?o) (posEmpty ?p3))
    :effect (and (rAt ?r ?p2) (not (rAt ?r ?p1)) (oAt ?o ?p3) (not (oAt ?o ?p2)) (posEmpty ?p2) (not (posEmpty ?p3))))
  (:action PushObstacleWhenDown
    :parameters (?r - robot ?o - obstacle ?p1 ?p2 ?p3 - pos)
    :precondition (and (dirIsDown ?r) (standing ?r) (handempty) (rAt ?r ?p1) (downTo ?p2 ?p1) (downTo ?p3 ?p2) (oAt ?o ?p2) (isHeavy ?o) (isMoveable ?o) (onGround ?o) (clear ?o) (posEmpty ?p3))
    :effect (and (rAt ?r ?p2) (not (rAt ?r ?p1)) (oAt ?o ?p3) (not (oAt ?o ?p2)) (posEmpty ?p2) (not (posEmpty ?p3))))
  (:action PushObstacleWhenLeft
    :parameters (?r - robot ?o - obstacle ?p1 ?p2 ?p3 - pos)
    :precondition (and (dirIsLeft ?r) (standing ?r) (handempty) (rAt ?r ?p1) (leftTo ?p2 ?p1) (leftTo ?p3 ?p2) (oAt ?o ?p2) (isHeavy ?o) (isMoveable ?o) (onGround ?o) (clear ?o) (posEmpty ?p3))
    :effect (and (rAt ?r ?p2) (not (rAt ?r ?p1)) (oAt ?o ?p3) (not (oAt ?o ?p2)) (posEmpty ?p2) (not (posEmpty ?p3))))
  (:action PushObstacleWhenRight
    :parameters (?r - robot ?o - obstacle ?p1 ?p2 ?p3 - pos)
    :precondition (and (dirIsRight ?r) (standing ?r) (handempty) (rAt ?r ?p1) (rightTo ?p2 ?p1) (rightTo ?p3 ?p2) (oAt ?o ?p2) (isHeavy ?o) (isMoveable ?o) (onGround ?o) (clear ?o) (posEmpty ?p3))
    :effect (and (rAt ?r ?p2) (not (rAt ?r ?p1)) (oAt ?o ?p3) (not (oAt ?o ?p2)) (posEmpty ?p2) (not (posEmpty ?p3))))

  ;; lift a tall object standing on the ground in front: the robot stands
  (:action PickUpTallFromGroundWhenUp
    :parameters (?r - robot ?o - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsUp ?r) (standing ?r) (handempty) (rAt ?r ?p1) (upTo ?p2 ?p1) (oAt ?o ?p2) (isMoveable ?o) (isTall ?o) (onGround ?o) (clear ?o))
    :effect (and (holding ?r ?o) (not (handempty)) (not (oAt ?o ?p2)) (not (onGround ?o)) (posEmpty ?p2)))
  (:action PickUpTallFromGroundWhenDown
    :parameters (?r - robot ?o - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsDown ?r) (standing ?r) (handempty) (rAt ?r ?p1) (downTo ?p2 ?p1) (oAt ?o ?p2) (isMoveable ?o) (isTall ?o) (onGround ?o) (clear ?o))
    :effect (and (holding ?r ?o) (not (handempty)) (not (oAt ?o ?p2)) (not (onGround ?o)) (posEmpty ?p2)))
  (:action PickUpTallFromGroundWhenLeft
    :parameters (?r - robot ?o - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsLeft ?r) (standing ?r) (handempty) (rAt ?r ?p1) (leftTo ?p2 ?p1) (oAt ?o ?p2) (isMoveable ?o) (isTall ?o) (onGround ?o) (clear ?o))
    :effect (and (holding ?r ?o) (not (handempty)) (not (oAt ?o ?p2)) (not (onGround ?o)) (posEmpty ?p2)))
  (:action PickUpTallFromGroundWhenRight
    :parameters (?r - robot ?o - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsRight ?r) (standing ?r) (handempty) (rAt ?r ?p1) (rightTo ?p2 ?p1) (oAt ?o ?p2) (isMoveable ?o) (isTall ?o) (onGround ?o) (clear ?o))
    :effect (and (holding ?r ?o) (not (handempty)) (not (oAt ?o ?p2)) (not (onGround ?o)) (posEmpty ?p2)))

  ;; lift a short object standing on the ground in front: the robot sits
  (:action PickUpShortFromGroundWhenUp
    :parameters (?r - robot ?o - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsUp ?r) (sitting ?r) (handempty) (rAt ?r ?p1) (upTo ?p2 ?p1) (oAt ?o ?p2) (isMoveable ?o) (isShort ?o) (onGround ?o) (clear ?o))
    :effect (and (holding ?r ?o) (not (handempty)) (not (oAt ?o ?p2)) (not (onGround ?o)) (posEmpty ?p2)))
  (:action PickUpShortFromGroundWhenDown
    :parameters (?r - robot ?o - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsDown ?r) (sitting ?r) (handempty) (rAt ?r ?p1) (downTo ?p2 ?p1) (oAt ?o ?p2) (isMoveable ?o) (isShort ?o) (onGround ?o) (clear ?o))
    :effect (and (holding ?r ?o) (not (handempty)) (not (oAt ?o ?p2)) (not (onGround ?o)) (posEmpty ?p2)))
  (:action PickUpShortFromGroundWhenLeft
    :parameters (?r - robot ?o - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsLeft ?r) (sitting ?r) (handempty) (rAt ?r ?p1) (leftTo ?p2 ?p1) (oAt ?o ?p2) (isMoveable ?o) (isShort ?o) (onGround ?o) (clear ?o))
    :effect (and (holding ?r ?o) (not (handempty)) (not (oAt ?o ?p2)) (not (onGround ?o)) (posEmpty ?p2)))
  (:action PickUpShortFromGroundWhenRight
    :parameters (?r - robot ?o - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsRight ?r) (sitting ?r) (handempty) (rAt ?r ?p1) (rightTo ?p2 ?p1) (oAt ?o ?p2) (isMoveable ?o) (isShort ?o) (onGround ?o) (clear ?o))
    :effect (and (holding ?r ?o) (not (handempty)) (not (oAt ?o ?p2)) (not (onGround ?o)) (posEmpty ?p2)))

  ;; lift a bottle ?o1 off the support ?o2 in front, standing (the cell stays occupied by ?o2)
  (:action PickUpFromObstacleWhenUp
    :parameters (?r - robot ?o1 ?o2 - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsUp ?r) (standing ?r) (handempty) (rAt ?r ?p1) (upTo ?p2 ?p1) (oAt ?o1 ?p2) (oAt ?o2 ?p2) (upon ?o1 ?o2) (isMoveable ?o1) (clear ?o1))
    :effect (and (holding ?r ?o1) (not (handempty)) (not (oAt ?o1 ?p2)) (not (upon ?o1 ?o2)) (clear ?o2)))
  (:action PickUpFromObstacleWhenDown
    :parameters (?r - robot ?o1 ?o2 - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsDown ?r) (standing ?r) (handempty) (rAt ?r ?p1) (downTo ?p2 ?p1) (oAt ?o1 ?p2) (oAt ?o2 ?p2) (upon ?o1 ?o2) (isMoveable ?o1) (clear ?o1))
    :effect (and (holding ?r ?o1) (not (handempty)) (not (oAt ?o1 ?p2)) (not (upon ?o1 ?o2)) (clear ?o2)))
  (:action PickUpFromObstacleWhenLeft
    :parameters (?r - robot ?o1 ?o2 - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsLeft ?r) (standing ?r) (handempty) (rAt ?r ?p1) (leftTo ?p2 ?p1) (oAt ?o1 ?p2) (oAt ?o2 ?p2) (upon ?o1 ?o2) (isMoveable ?o1) (clear ?o1))
    :effect (and (holding ?r ?o1) (not (handempty)) (not (oAt ?o1 ?p2)) (not (upon ?o1 ?o2)) (clear ?o2)))
  (:action PickUpFromObstacleWhenRight
    :parameters (?r - robot ?o1 ?o2 - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsRight ?r) (standing ?r) (handempty) (rAt ?r ?p1) (rightTo ?p2 ?p1) (oAt ?o1 ?p2) (oAt ?o2 ?p2) (upon ?o1 ?o2) (isMoveable ?o1) (clear ?o1))
    :effect (and (holding ?r ?o1) (not (handempty)) (not (oAt ?o1 ?p2)) (not (upon ?o1 ?o2)) (clear ?o2)))

  ;; put the held object down on the free cell in front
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

  ;; put the held bottle ?o1 on the clear support ?o2 in front (a heavy box or a container; containers never)
  (:action PlaceOnObstacleWhenUp
    :parameters (?r - robot ?o1 ?o2 - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsUp ?r) (holding ?r ?o1) (isBottle ?o1) (rAt ?r ?p1) (upTo ?p2 ?p1) (oAt ?o2 ?p2) (isSupport ?o2) (clear ?o2))
    :effect (and (handempty) (not (holding ?r ?o1)) (oAt ?o1 ?p2) (upon ?o1 ?o2) (not (clear ?o2))))
  (:action PlaceOnObstacleWhenDown
    :parameters (?r - robot ?o1 ?o2 - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsDown ?r) (holding ?r ?o1) (isBottle ?o1) (rAt ?r ?p1) (downTo ?p2 ?p1) (oAt ?o2 ?p2) (isSupport ?o2) (clear ?o2))
    :effect (and (handempty) (not (holding ?r ?o1)) (oAt ?o1 ?p2) (upon ?o1 ?o2) (not (clear ?o2))))
  (:action PlaceOnObstacleWhenLeft
    :parameters (?r - robot ?o1 ?o2 - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsLeft ?r) (holding ?r ?o1) (isBottle ?o1) (rAt ?r ?p1) (leftTo ?p2 ?p1) (oAt ?o2 ?p2) (isSupport ?o2) (clear ?o2))
    :effect (and (handempty) (not (holding ?r ?o1)) (oAt ?o1 ?p2) (upon ?o1 ?o2) (not (clear ?o2))))
  (:action PlaceOnObstacleWhenRight
    :parameters (?r - robot ?o1 ?o2 - obstacle ?p1 ?p2 - pos)
    :precondition (and (dirIsRight ?r) (holding ?r ?o1) (isBottle ?o1) (rAt ?r ?p1) (rightTo ?p2 ?p1) (oAt ?o2 ?p2) (isSupport ?o2) (clear ?o2))
    :effect (and (handempty) (not (holding ?r ?o1)) (oAt ?o1 ?p2) (upon ?o1 ?o2) (not (clear ?o2))))
)
