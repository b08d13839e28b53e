; 15 pigeons and 15 holes: solvable at once; without h14 it is pigeons-hard (unsolvable, slow to refute).
(define (problem pigeons-15)
  (:domain pigeons)
  (:objects b0 b1 b2 b3 b4 b5 b6 b7 b8 b9 b10 b11 b12 b13 b14 - pigeon h0 h1 h2 h3 h4 h5 h6 h7 h8 h9 h10 h11 h12 h13 h14 - hole)
  (:init (unplaced b0) (unplaced b1) (unplaced b2) (unplaced b3) (unplaced b4) (unplaced b5) (unplaced b6) (unplaced b7) (unplaced b8) (unplaced b9) (unplaced b10) (unplaced b11) (unplaced b12) (unplaced b13) (unplaced b14) (free h0) (free h1) (free h2) (free h3) (free h4) (free h5) (free h6) (free h7) (free h8) (free h9) (free h10) (free h11) (free h12) (free h13) (free h14))
  (:goal (and (placed b0) (placed b1) (placed b2) (placed b3) (placed b4) (placed b5) (placed b6) (placed b7) (placed b8) (placed b9) (placed b10) (placed b11) (placed b12) (placed b13) (placed b14))))
