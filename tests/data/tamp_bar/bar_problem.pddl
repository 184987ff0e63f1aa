; kauthpy test fixture (our own).
(define (problem tiny_bar_glass)
  (:domain tiny_bar)
  (:objects MADAR - robot LEFT-HAND - hand HOME SHELF TABLE1 - location
            SHELF_1 TABLE1_LEFT - section GLASS1 - object)
  (:init (at MADAR HOME) (free-hand LEFT-HAND) (obj-at GLASS1 SHELF_1)
         (section-of SHELF_1 SHELF) (section-of TABLE1_LEFT TABLE1))
  (:goal (obj-at GLASS1 TABLE1_LEFT)))
