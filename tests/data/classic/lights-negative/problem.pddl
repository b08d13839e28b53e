; a comment before the problem: FD and VAL read it as it is
(define (problem lights-3)
  (:domain lights-negative)
  (:objects s1 s2 s3 - switch l1 l2 l3 - lamp)
  (:init (wired s1 l1) (wired s2 l2) (wired s3 l3) (pressed s2) (on l2))
  (:goal (and (on l1) (not (on l2)) (on l3))))
