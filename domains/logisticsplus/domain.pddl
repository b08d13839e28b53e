;; LogisticsPlus: logistics with unit-capacity vehicles, package stacks, locked hubs and key packages.
;; Untyped; OBJ TRUCK AIRPLANE LOCATION CITY AIRPORT are type predicates. The domain keeps the name of the
;; published release ("difficultlogistics") so its problems, which say (:domain difficultlogistics), load.
;; Stacks: (on-ground p) marks a stack's bottom, (on p q) p directly on q, (clear p) nothing on p.
;; (ground-free l): no stack stands on l's ground, so a package may be unloaded to it.
(define (domain difficultlogistics)
  (:requirements :strips :negative-preconditions)
  (:predicates
    (OBJ ?o) (TRUCK ?t) (AIRPLANE ?a) (LOCATION ?l) (CITY ?c) (AIRPORT ?l)
    (at ?x ?l) (in ?o ?v) (in-city ?l ?c)
    (road ?from ?to) (air-link ?from ?to)
    (on-ground ?o) (on ?o ?below) (clear ?o)
    (ground-free ?l) (slot-free ?v)
    (locked ?l) (switch-for ?panel ?l) (key-package ?o))

  ;; ---- trucks: load and unload, from/to the ground or the top of a stack
  (:action LOAD-TRUCK-FROM-GROUND
    :parameters (?obj ?truck ?loc)
    :precondition (and (OBJ ?obj) (TRUCK ?truck) (LOCATION ?loc)
                       (at ?truck ?loc) (at ?obj ?loc) (on-ground ?obj) (clear ?obj) (slot-free ?truck))
    :effect (and (not (at ?obj ?loc)) (not (on-ground ?obj)) (in ?obj ?truck)
                 (not (slot-free ?truck)) (ground-free ?loc)))

  (:action LOAD-TRUCK-FROM-STACK
    :parameters (?obj ?below ?truck ?loc)
    :precondition (and (OBJ ?obj) (OBJ ?below) (TRUCK ?truck) (LOCATION ?loc)
                       (at ?truck ?loc) (at ?obj ?loc) (at ?below ?loc) (on ?obj ?below)
                       (clear ?obj) (slot-free ?truck))
    :effect (and (not (at ?obj ?loc)) (not (on ?obj ?below)) (clear ?below) (in ?obj ?truck)
                 (not (slot-free ?truck))))

  (:action UNLOAD-TRUCK-TO-GROUND
    :parameters (?obj ?truck ?loc)
    :precondition (and (OBJ ?obj) (TRUCK ?truck) (LOCATION ?loc)
                       (at ?truck ?loc) (in ?obj ?truck) (ground-free ?loc))
    :effect (and (not (in ?obj ?truck)) (slot-free ?truck) (at ?obj ?loc) (on-ground ?obj) (clear ?obj)
                 (not (ground-free ?loc))))

  (:action UNLOAD-TRUCK-ONTO
    :parameters (?obj ?below ?truck ?loc)
    :precondition (and (OBJ ?obj) (OBJ ?below) (TRUCK ?truck) (LOCATION ?loc)
                       (at ?truck ?loc) (in ?obj ?truck) (at ?below ?loc) (clear ?below))
    :effect (and (not (in ?obj ?truck)) (slot-free ?truck) (at ?obj ?loc) (on ?obj ?below) (clear ?obj)
                 (not (clear ?below))))

  ;; ---- airplanes: the same four, at airports
  (:action LOAD-AIRPLANE-FROM-GROUND
    :parameters (?obj ?airplane ?loc)
    :precondition (and (OBJ ?obj) (AIRPLANE ?airplane) (LOCATION ?loc)
                       (at ?airplane ?loc) (at ?obj ?loc) (on-ground ?obj) (clear ?obj) (slot-free ?airplane))
    :effect (and (not (at ?obj ?loc)) (not (on-ground ?obj)) (in ?obj ?airplane)
                 (not (slot-free ?airplane)) (ground-free ?loc)))

  (:action LOAD-AIRPLANE-FROM-STACK
    :parameters (?obj ?below ?airplane ?loc)
    :precondition (and (OBJ ?obj) (OBJ ?below) (AIRPLANE ?airplane) (LOCATION ?loc)
                       (at ?airplane ?loc) (at ?obj ?loc) (at ?below ?loc) (on ?obj ?below)
                       (clear ?obj) (slot-free ?airplane))
    :effect (and (not (at ?obj ?loc)) (not (on ?obj ?below)) (clear ?below) (in ?obj ?airplane)
                 (not (slot-free ?airplane))))

  (:action UNLOAD-AIRPLANE-TO-GROUND
    :parameters (?obj ?airplane ?loc)
    :precondition (and (OBJ ?obj) (AIRPLANE ?airplane) (LOCATION ?loc)
                       (at ?airplane ?loc) (in ?obj ?airplane) (ground-free ?loc))
    :effect (and (not (in ?obj ?airplane)) (slot-free ?airplane) (at ?obj ?loc) (on-ground ?obj) (clear ?obj)
                 (not (ground-free ?loc))))

  (:action UNLOAD-AIRPLANE-ONTO
    :parameters (?obj ?below ?airplane ?loc)
    :precondition (and (OBJ ?obj) (OBJ ?below) (AIRPLANE ?airplane) (LOCATION ?loc)
                       (at ?airplane ?loc) (in ?obj ?airplane) (at ?below ?loc) (clear ?below))
    :effect (and (not (in ?obj ?airplane)) (slot-free ?airplane) (at ?obj ?loc) (on ?obj ?below) (clear ?obj)
                 (not (clear ?below))))

  ;; ---- a truck carrying a key package at a hub's panel unlocks the hub
  (:action ACTIVATE-SWITCH
    :parameters (?key ?truck ?panel ?loc)
    :precondition (and (OBJ ?key) (key-package ?key) (TRUCK ?truck) (LOCATION ?panel) (LOCATION ?loc)
                       (at ?truck ?panel) (in ?key ?truck) (switch-for ?panel ?loc) (locked ?loc))
    :effect (not (locked ?loc)))

  ;; ---- movement: trucks on directed roads inside a city, never into a locked location; planes on air links
  (:action DRIVE-TRUCK
    :parameters (?truck ?loc-from ?loc-to ?city)
    :precondition (and (TRUCK ?truck) (LOCATION ?loc-from) (LOCATION ?loc-to) (CITY ?city)
                       (at ?truck ?loc-from) (in-city ?loc-from ?city) (in-city ?loc-to ?city)
                       (road ?loc-from ?loc-to) (not (locked ?loc-to)))
    :effect (and (not (at ?truck ?loc-from)) (at ?truck ?loc-to)))

  (:action FLY-AIRPLANE
    :parameters (?airplane ?loc-from ?loc-to)
    :precondition (and (AIRPLANE ?airplane) (AIRPORT ?loc-from) (AIRPORT ?loc-to)
                       (at ?airplane ?loc-from) (air-link ?loc-from ?loc-to))
    :effect (and (not (at ?airplane ?loc-from)) (at ?airplane ?loc-to)))
)
