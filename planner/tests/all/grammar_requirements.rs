//! Requirement flags: the supported ones parse, unsupported and unknown ones are refused by name
//! at their location, and missing or over-declared ones are accepted (inferred from use).

use crate::common;

use common::{domain, located, parse};
use planner::{Error, ast::Requirement};

#[test]
fn every_supported_flag_parses_in_order_once() {
    let d = domain(
        "(define (domain d) (:requirements :strips :typing :negative-preconditions
           :disjunctive-preconditions :equality :existential-preconditions
           :universal-preconditions :quantified-preconditions :conditional-effects :adl
           :action-costs :fluents :numeric-fluents :derived-predicates :strips))",
    );
    assert_eq!(d.requirements, Requirement::ALL.to_vec());
}

#[test]
fn flags_are_case_insensitive() {
    let d = domain("(define (domain d) (:REQUIREMENTS :STRIPS :Typing))");
    assert_eq!(d.requirements, vec![Requirement::Strips, Requirement::Typing]);
}

#[test]
fn empty_and_missing_requirements_are_accepted() {
    assert!(domain("(define (domain d) (:requirements))").requirements.is_empty());
    let d = domain(
        "(define (domain d) (:predicates (p ?x) (q))
           (:action a :parameters (?x) :precondition (or (p ?x) (not (q))) :effect (q)))",
    );
    assert!(d.requirements.is_empty());
    assert_eq!(d.actions.len(), 1);
}

#[test]
fn adl_implies_its_parts() {
    let d = domain("(define (domain d) (:requirements :adl))");
    assert!(d.declares(Requirement::ConditionalEffects));
    assert!(d.declares(Requirement::ExistentialPreconditions));
    assert!(!d.declares(Requirement::ActionCosts));
    let d = domain("(define (domain d) (:requirements :quantified-preconditions))");
    assert!(d.declares(Requirement::UniversalPreconditions));
    assert!(!d.declares(Requirement::ConditionalEffects));
}

#[test]
fn unsupported_flags_are_refused_by_name_at_their_place() {
    for (flag, what) in [
        (":durative-actions", "durative actions"),
        (":timed-initial-literals", "timed initial literals"),
        (":preferences", "preferences"),
        (":constraints", "constraints"),
        (":duration-inequalities", "duration inequalities"),
        (":object-fluents", "object fluents"),
    ] {
        let text = format!("(define (domain d)\n  (:requirements :strips {flag}))");
        let error = parse(&text).expect_err(flag);
        assert!(matches!(error, Error::Unsupported { .. }), "{flag}: {error}");
        assert!(error.is_unsupported());
        let (message, line, column) = located(&error);
        assert!(message.contains(flag), "{message}");
        assert!(message.contains(what), "{message}");
        assert_eq!((line, column), (2, 26), "{flag}");
    }
}

#[test]
fn unknown_flags_are_refused_with_the_list_of_known_ones() {
    let error =
        parse("(define (domain d) (:requirements :strips :teleportation))").expect_err("unknown");
    assert!(matches!(&error, Error::UnknownRequirement { name, .. } if name == ":teleportation"));
    assert_eq!(located(&error).2, 43);
}

#[test]
fn unsupported_sections_are_refused_by_name() {
    let error = parse(
        "(define (domain d)\n (:predicates (p))\n (:durative-action a :parameters () :duration (= ?duration 1)\n   :condition (at start (p)) :effect (at end (p))))",
    )
    .expect_err("durative");
    let (message, line, column) = located(&error);
    assert!(message.contains("durative actions"), "{message}");
    assert_eq!((line, column), (3, 2));
    // Derived predicates are supported: the rule parses (see derived_adl.rs).
    let d = domain("(define (domain d) (:predicates (p) (q)) (:derived (p) (q)))");
    assert_eq!(d.derived.len(), 1);
}

#[test]
fn numeric_fluents_beyond_action_costs_are_refused_where_used() {
    // Declaring :numeric-fluents is accepted (IPC files over-declare); using them is not.
    let error = parse(
        "(define (domain d) (:requirements :numeric-fluents) (:functions (fuel) - number)
           (:action a :parameters () :precondition (>= (fuel) 1) :effect (decrease (fuel) 1)))",
    )
    .expect_err("numeric");
    assert!(error.is_unsupported());
    assert!(error.to_string().contains("numeric comparison"), "{error}");
    let error = parse(
        "(define (domain d) (:functions (fuel) - number)
           (:action a :parameters () :effect (assign (fuel) 1)))",
    )
    .expect_err("assign");
    assert!(error.to_string().contains("`assign`"), "{error}");
}

#[test]
fn problems_may_declare_requirements_and_refuse_timed_literals() {
    let p = common::problem(
        "(define (problem p) (:domain d) (:requirements :strips) (:init) (:goal (and)))",
    );
    assert_eq!(p.requirements, vec![Requirement::Strips]);
    let error = parse("(define (problem p) (:domain d) (:init (at 10 (p))) (:goal (p)))")
        .expect_err("timed literal");
    assert!(error.to_string().contains("timed initial literal"), "{error}");
}
