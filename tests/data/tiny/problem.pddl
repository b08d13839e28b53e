; Carry Key from r2 to r3 and light r3; junk and r4 are distractors; (between r1 r2 r4) is the ternary atom.
(define (problem tiny-1)
  (:domain tiny)
  (:objects r1 r2 r3 r4 - room Key junk - item bot - agent)
  (:init
    (at bot r1) (in Key r2) (in junk r4)
    (door r1 r2) (door r2 r1) (door r2 r3)
    (between r1 r2 r4)
    (lit r1) (open r2) (free))
  (:goal (and (in Key r3) (lit r3))))
