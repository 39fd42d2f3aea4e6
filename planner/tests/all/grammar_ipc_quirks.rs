//! What real IPC files contain and Fast Downward reads: glued variables, repeated variables in
//! predicate declarations, upper case, comments anywhere, any section order, a domain and a
//! problem in one file, constants repeated as objects, `(not ...)` in the initial state.

use crate::common;

use common::{check, domain, parse, problem};
use planner::ast::{Atom, Condition, InitFact, Term};

#[test]
fn a_variable_glued_to_a_name() {
    let d = domain(
        "(define (domain d) (:predicates (aircraft?a) (at?x?y))
           (:action fly :parameters (?a) :precondition (aircraft?a) :effect (at?a?a)))",
    );
    assert_eq!(d.predicates[0].parameters[0].name, "?a");
    assert_eq!(d.predicates[1].parameters.len(), 2);
    assert_eq!(
        d.actions[0].precondition,
        Condition::Atom(Atom::new("aircraft", vec![Term::Variable("?a".into())]))
    );
}

#[test]
fn a_repeated_variable_in_a_predicate_declaration() {
    let d = domain("(define (domain d) (:predicates (in ?obj ?obj)))");
    assert_eq!(d.predicates[0].parameters.len(), 2);
    check(
        "(define (domain d) (:predicates (in ?obj ?obj)))",
        "(define (problem p) (:domain d) (:objects a b) (:init (in a b)) (:goal (in b a)))",
    )
    .expect("repeated variables in declarations are accepted");
}

#[test]
fn upper_case_keywords_and_names_are_lower_cased() {
    let text = "(DEFINE (DOMAIN Blocks) (:REQUIREMENTS :STRIPS) (:PREDICATES (On ?X ?Y) (Clear ?X))
      (:ACTION Stack :PARAMETERS (?X ?Y) :PRECONDITION (AND (Clear ?Y) (NOT (On ?X ?Y)))
        :EFFECT (AND (On ?X ?Y) (NOT (Clear ?Y)))))";
    let d = domain(text);
    assert_eq!(d.name, "blocks");
    assert_eq!(d.actions[0].name, "stack");
    assert_eq!(d.predicates[0].parameters[0].name, "?x");
    let p = problem(
        "(define (PROBLEM B1) (:DOMAIN BLOCKS) (:OBJECTS A B) (:INIT (CLEAR A)) (:GOAL (ON A B)))",
    );
    assert_eq!(p.domain, "blocks");
    assert_eq!(p.init, vec![InitFact::Atom(Atom::new("clear", vec![Term::Constant("a".into())]))]);
}

#[test]
fn comments_anywhere_and_odd_white_space() {
    let d = domain(
        "; a header\n(define ; after define\n (domain d);x\n\t(:predicates\r\n (p) ; p\n ;(q)\n )\n) ; trailing",
    );
    assert_eq!(d.predicates.len(), 1);
}

#[test]
fn a_keyword_prefix_is_a_name() {
    // `android`, `order`, `nothing`, `atom` start like keywords but are names.
    let d =
        domain("(define (domain d) (:predicates (android) (order) (nothing) (atom) (whenever)))");
    let names: Vec<&str> = d.predicates.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, ["android", "order", "nothing", "atom", "whenever"]);
}

#[test]
fn sections_in_any_order_and_names_with_underscores_and_digits() {
    let d = domain(
        "(define (domain d) (:predicates (p_1 ?x)) (:action a-1 :parameters (?x) :effect (p_1 ?x))
           (:types t_2) (:constants c-3 - t_2))",
    );
    assert_eq!(d.actions[0].name, "a-1");
    assert_eq!(d.constants[0].name, "c-3");
}

#[test]
fn a_domain_and_a_problem_in_one_file() {
    let document = parse(
        "(define (domain d) (:predicates (p)) (:action a :parameters () :effect (p)))
         (define (problem q) (:domain d) (:init) (:goal (p)))",
    )
    .expect("both");
    assert!(document.domain.is_some() && document.problem.is_some());
}

#[test]
fn constants_repeated_as_objects_and_negations_in_init() {
    check(
        "(define (domain d) (:types t) (:constants c - t) (:predicates (p ?x - t)))",
        "(define (problem q) (:domain d) (:objects c o - t) (:init (p o) (not (p c))) (:goal (p c)))",
    )
    .expect("a constant repeated with its type");
    let p = problem("(define (problem q) (:domain d) (:init (p o) (not (p c))) (:goal (p c)))");
    assert_eq!(p.init.len(), 1, "(not ...) in init says what the closed world says");
}

#[test]
fn an_action_without_parameters_or_precondition() {
    let d = domain("(define (domain d) (:predicates (p)) (:action a :effect (p)))");
    assert!(d.actions[0].parameters.is_empty());
    assert_eq!(d.actions[0].precondition, Condition::True);
}
