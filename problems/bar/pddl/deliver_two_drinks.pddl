; Two filled glasses to two customer tables: glass1 to TABLE1-LEFT and glass2 to TABLE2-LEFT,
; both arms retracted at the end.
(define (problem deliver_two_drinks)
  (:domain robot_bartender)
  (:objects
    MADAR - robot
    HOME SHELF TABLE1 TABLE2 - location   ; PREPARATION-TABLE is a domain constant
    SHELF_1 SHELF_2 SHELF_3 SHELF_4 PREP-SECTION1 PREP-SECTION2 TABLE1-LEFT TABLE1-RIGHT TABLE2-LEFT TABLE2-RIGHT - section
    glass1 glass2 glass3 glass4 - glass)
  (:init
    (at MADAR HOME)
    (free-hand LEFT-HAND) (free-hand RIGHT-HAND)
    (arm-retracted LEFT-HAND) (arm-retracted RIGHT-HAND)
    (obj-at glass1 SHELF_1) (glass-empty glass1)
    (obj-at glass2 SHELF_2) (glass-empty glass2)
    (obj-at glass3 SHELF_3) (glass-empty glass3)
    (obj-at glass4 SHELF_4) (glass-empty glass4)
    (section-free PREP-SECTION1) (section-free PREP-SECTION2) (section-free TABLE1-LEFT) (section-free TABLE1-RIGHT) (section-free TABLE2-LEFT) (section-free TABLE2-RIGHT)
    (section-of SHELF_1 SHELF) (section-of SHELF_2 SHELF) (section-of SHELF_3 SHELF) (section-of SHELF_4 SHELF)
    (section-of PREP-SECTION1 PREPARATION-TABLE) (section-of PREP-SECTION2 PREPARATION-TABLE)
    (section-of TABLE1-LEFT TABLE1) (section-of TABLE1-RIGHT TABLE1)
    (section-of TABLE2-LEFT TABLE2) (section-of TABLE2-RIGHT TABLE2)
    ; every location is connected with every other one, both ways
    (connected HOME SHELF) (connected SHELF HOME)
    (connected HOME PREPARATION-TABLE) (connected PREPARATION-TABLE HOME)
    (connected HOME TABLE1) (connected TABLE1 HOME)
    (connected HOME TABLE2) (connected TABLE2 HOME)
    (connected SHELF PREPARATION-TABLE) (connected PREPARATION-TABLE SHELF)
    (connected SHELF TABLE1) (connected TABLE1 SHELF)
    (connected SHELF TABLE2) (connected TABLE2 SHELF)
    (connected PREPARATION-TABLE TABLE1) (connected TABLE1 PREPARATION-TABLE)
    (connected PREPARATION-TABLE TABLE2) (connected TABLE2 PREPARATION-TABLE)
    (connected TABLE1 TABLE2) (connected TABLE2 TABLE1)
  )
  (:goal (and
    (obj-at glass1 TABLE1-LEFT) (glass-filled glass1)
    (obj-at glass2 TABLE2-LEFT) (glass-filled glass2)
    (arm-retracted LEFT-HAND) (arm-retracted RIGHT-HAND))))
