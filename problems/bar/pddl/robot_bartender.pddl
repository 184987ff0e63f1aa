; The robotic bartender (issue 3, point 6): the seed's domain (predicates of its Table 8, actions of
; its Table 9) with typing and constants, for problems/bar/.
;
; Changes to the seed, and why:
; * prepare_drink needs both hands free and both arms retracted (as in the seed), but the seed's
;   plan went to the preparation table holding the glass and prepared the drink at once. The mend:
;   the glass is poured while it stands on a preparation-table section, so a plan places the glass
;   on PREP-SECTION1/2, prepares the drink (one arm picks the bottle that stands on the preparation
;   table, pours over the glass and puts the bottle back), then picks the glass again. This is the
;   physically sensible order and every step is an ordinary pick/place the motion layer can refine.
; * section-free (new): a section holds at most one object, because each section is one resting
;   place with one grasp pose (one arm configuration per hand). place needs it, pick gives it back.
;   Without it a planner may put two glasses on the same spot.
; * retractarm also requires (section-of ?s ?l), so each grounding names a section of the location
;   the robot is at (one tampconfig entry per hand and section, nothing spurious).
; * glasses have their own type glass (the seed's "object", PDDL's root type, would let hands and
;   robots be picked).
; No negative preconditions are needed: every negative condition has a positive twin
; (free-hand/holding, arm-retracted/hand-at, glass-empty/glass-filled, section-free/obj-at).
(define (domain robot_bartender)
  (:requirements :strips :typing)
  (:types robot hand location section glass)
  (:constants LEFT-HAND RIGHT-HAND - hand
              PREPARATION-TABLE - location)
  (:predicates
    (at ?r - robot ?l - location)            ; the robot's base is at location ?l
    (holding ?h - hand ?o - glass)           ; hand ?h holds glass ?o
    (obj-at ?o - glass ?s - section)         ; glass ?o stands on section ?s
    (hand-at ?h - hand ?s - section)         ; the arm of ?h is out, its gripper at section ?s
    (section-of ?s - section ?l - location)  ; section ?s is reachable from location ?l
    (free-hand ?h - hand)                    ; ?h holds nothing
    (connected ?l1 - location ?l2 - location)
    (arm-retracted ?h - hand)                ; the arm of ?h is in its retracted pose
    (glass-empty ?o - glass)
    (glass-filled ?o - glass)
    (section-free ?s - section))             ; nothing stands on section ?s

  ; drive the base; both arms must be retracted
  (:action move
    :parameters (?r - robot ?from - location ?to - location)
    :precondition (and (at ?r ?from) (connected ?from ?to)
                       (arm-retracted LEFT-HAND) (arm-retracted RIGHT-HAND))
    :effect (and (not (at ?r ?from)) (at ?r ?to)))

  ; bring one arm from its retracted pose to a section of the current location
  (:action approach_section
    :parameters (?r - robot ?h - hand ?l - location ?s - section)
    :precondition (and (at ?r ?l) (section-of ?s ?l)
                       (arm-retracted LEFT-HAND) (arm-retracted RIGHT-HAND))
    :effect (and (hand-at ?h ?s) (not (arm-retracted ?h))))

  ; bring the arm back from the section to its retracted pose
  (:action retractarm
    :parameters (?r - robot ?h - hand ?l - location ?s - section)
    :precondition (and (at ?r ?l) (section-of ?s ?l) (hand-at ?h ?s))
    :effect (and (not (hand-at ?h ?s)) (arm-retracted ?h)))

  ; close the gripper of ?h on the glass standing on the section it is at
  (:action pick
    :parameters (?r - robot ?h - hand ?o - glass ?s - section)
    :precondition (and (free-hand ?h) (hand-at ?h ?s) (obj-at ?o ?s))
    :effect (and (not (free-hand ?h)) (holding ?h ?o) (not (obj-at ?o ?s)) (section-free ?s)))

  ; open the gripper: the held glass now stands on the section
  (:action place
    :parameters (?r - robot ?h - hand ?o - glass ?s - section)
    :precondition (and (holding ?h ?o) (hand-at ?h ?s) (section-free ?s))
    :effect (and (free-hand ?h) (obj-at ?o ?s) (not (holding ?h ?o)) (not (section-free ?s))))

  ; pour into a glass standing on a preparation-table section (both hands free, arms retracted:
  ; one arm picks the bottle on the preparation table, pours, puts it back and retracts)
  (:action prepare_drink
    :parameters (?r - robot ?o - glass ?s - section)
    :precondition (and (at ?r PREPARATION-TABLE) (section-of ?s PREPARATION-TABLE)
                       (obj-at ?o ?s) (glass-empty ?o)
                       (free-hand LEFT-HAND) (free-hand RIGHT-HAND)
                       (arm-retracted LEFT-HAND) (arm-retracted RIGHT-HAND))
    :effect (and (not (glass-empty ?o)) (glass-filled ?o))))
