; kauthpy test fixture (our own): a tiny bar with a shelf.
(define (domain tiny_bar)
  (:requirements :strips :typing)
  (:types robot hand location section object)
  (:predicates (at ?r - robot ?l - location) (section-of ?s - section ?l - location)
               (free-hand ?h - hand) (holding ?h - hand ?o - object) (obj-at ?o - object ?s - section)
               (filled ?o - object))
  (:action move
    :parameters (?r - robot ?from - location ?to - location)
    :precondition (at ?r ?from)
    :effect (and (at ?r ?to) (not (at ?r ?from))))
  (:action pick
    :parameters (?r - robot ?h - hand ?o - object ?s - section)
    :precondition (and (free-hand ?h) (obj-at ?o ?s))
    :effect (and (holding ?h ?o) (not (free-hand ?h)) (not (obj-at ?o ?s))))
  (:action place
    :parameters (?r - robot ?h - hand ?o - object ?s - section)
    :precondition (holding ?h ?o)
    :effect (and (free-hand ?h) (obj-at ?o ?s) (not (holding ?h ?o))))
  (:action prepare_drink
    :parameters (?r - robot ?o - object ?s - section)
    :precondition (obj-at ?o ?s)
    :effect (filled ?o)))
