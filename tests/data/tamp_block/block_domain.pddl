; kauthpy test fixture (our own): a picker that fetches a block from a shelf section and serves it on a table.
(define (domain block_shop)
  (:requirements :strips :typing)
  (:types robot location section block)
  (:predicates (at ?r - robot ?l - location) (connected ?a - location ?b - location)
               (section-of ?s - section ?l - location) (on ?b - block ?s - section)
               (holding ?r - robot ?b - block) (hand-empty ?r - robot) (retracted ?r - robot)
               (arm-at ?r - robot ?s - section) (served ?s - section))
  (:action move
    :parameters (?r - robot ?from - location ?to - location)
    :precondition (and (at ?r ?from) (connected ?from ?to) (retracted ?r))
    :effect (and (at ?r ?to) (not (at ?r ?from))))
  (:action approach_section
    :parameters (?r - robot ?l - location ?s - section)
    :precondition (and (at ?r ?l) (section-of ?s ?l) (retracted ?r))
    :effect (and (arm-at ?r ?s) (not (retracted ?r))))
  (:action retractarm
    :parameters (?r - robot ?l - location ?s - section)
    :precondition (and (at ?r ?l) (arm-at ?r ?s))
    :effect (and (retracted ?r) (not (arm-at ?r ?s))))
  (:action pick
    :parameters (?r - robot ?b - block ?s - section)
    :precondition (and (arm-at ?r ?s) (on ?b ?s) (hand-empty ?r))
    :effect (and (holding ?r ?b) (not (on ?b ?s)) (not (hand-empty ?r))))
  (:action place
    :parameters (?r - robot ?b - block ?s - section)
    :precondition (and (arm-at ?r ?s) (holding ?r ?b))
    :effect (and (on ?b ?s) (hand-empty ?r) (not (holding ?r ?b)) (served ?s))))
