; kauthpy test fixture (our own): serve one block on T1; S1 (on SHELF_A, one move from HOME) is closer than
; S2 (on SHELF_B, reached through SHELF_A), so the shortest plan fetches BLOCK1 from S1.
(define (problem serve_one_block)
  (:domain block_shop)
  (:objects PICKER - robot HOME SHELF_A SHELF_B TABLE - location S1 S2 T1 - section BLOCK1 BLOCK2 - block)
  (:init (at PICKER HOME) (hand-empty PICKER) (retracted PICKER)
         (connected HOME SHELF_A) (connected SHELF_A HOME) (connected SHELF_A SHELF_B) (connected SHELF_B SHELF_A)
         (connected SHELF_A TABLE) (connected TABLE SHELF_A) (connected SHELF_B TABLE) (connected TABLE SHELF_B)
         (section-of S1 SHELF_A) (section-of S2 SHELF_B) (section-of T1 TABLE)
         (on BLOCK1 S1) (on BLOCK2 S2))
  (:goal (served T1)))
