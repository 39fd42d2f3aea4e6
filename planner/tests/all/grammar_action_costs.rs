//! `:action-costs`: `total-cost`, static cost functions, `increase`, init values, the metric.

use crate::common;

use common::{LOGISTICS, check, domain, located, parse, problem};
use planner::{
    Error,
    ast::{CostExpr, Effect, FunctionTerm, InitFact, Metric, Term},
};

#[test]
fn functions_increase_values_and_metric() {
    let d = domain(LOGISTICS);
    let names: Vec<&str> = d.functions.iter().map(|f| f.name.as_str()).collect();
    assert_eq!(names, ["total-cost", "road-length"]);
    assert_eq!(d.functions[1].parameters.len(), 2);
    let cost = d.actions[0].effect.last().expect("an effect");
    let expected = FunctionTerm::new(
        "road-length",
        vec![Term::Variable("?a".into()), Term::Variable("?b".into())],
    );
    assert_eq!(*cost, Effect::IncreaseTotalCost(CostExpr::Function(expected)));
    let p = problem(
        "(define (problem p) (:domain logistics) (:objects a b - place)
           (:init (= (total-cost) 0) (= (road-length a b) 5) (road a b))
           (:goal (and)) (:metric minimize (total-cost)))",
    );
    assert_eq!(p.metric, Some(Metric::MinimizeTotalCost));
    assert!(
        matches!(&p.init[1], InitFact::Value { function, value: 5 } if function.function == "road-length")
    );
}

#[test]
fn constant_costs_and_unparenthesised_total_cost() {
    let d = domain(
        "(define (domain d) (:functions (total-cost) - number) (:predicates (p))
           (:action a :parameters () :effect (and (p) (increase total-cost 3))))",
    );
    assert_eq!(d.actions[0].effect[1], Effect::IncreaseTotalCost(CostExpr::Number(3)));
}

#[test]
fn costs_must_be_non_negative_integers() {
    for amount in ["-1", "2.5"] {
        let text = format!(
            "(define (domain d) (:functions (total-cost))\n (:action a :parameters () :effect (increase (total-cost) {amount})))"
        );
        let error = parse(&text).expect_err(amount);
        assert!(matches!(&error, Error::Number { text, .. } if text == amount), "{error}");
        assert_eq!((located(&error).1, located(&error).2), (2, 59));
    }
}

#[test]
fn increasing_another_function_or_another_metric_is_unsupported() {
    let error = parse(
        "(define (domain d) (:functions (fuel)) (:action a :parameters () :effect (increase (fuel) 1)))",
    )
    .expect_err("fuel");
    assert!(error.is_unsupported() && error.to_string().contains("(fuel)"), "{error}");
    for metric in ["(:metric maximize (total-cost))", "(:metric minimize (total-time))"] {
        let error = parse(&format!("(define (problem p) (:domain d) (:goal (and)) {metric})"))
            .expect_err(metric);
        assert!(error.is_unsupported(), "{error}");
    }
}

#[test]
fn function_misuse_is_caught_by_the_checks() {
    let p = "(define (problem p) (:domain logistics) (:objects a b - place) (:goal (and)))";
    // A function used as a predicate.
    let error =
        check(&LOGISTICS.replace("(at ?t ?a) (road ?a ?b)", "(at ?t ?a) (road-length ?a ?b)"), p)
            .expect_err("function as predicate");
    assert!(matches!(error, Error::FunctionMisuse { .. }), "{error}");
    // A cost function with the wrong arity.
    let error = check(&LOGISTICS.replace("(road-length ?a ?b)))))", "(road-length ?a)))))"), p)
        .expect_err("arity");
    assert!(
        matches!(&error, Error::Arity { name, expected: 2, found: 1, .. } if name == "road-length"),
        "{error}"
    );
    // `increase` without a declared total-cost.
    let error =
        check(&LOGISTICS.replace("(total-cost) - number ", ""), p).expect_err("no total-cost");
    assert!(error.to_string().contains("does not declare `total-cost`"), "{error}");
    // A metric over a domain without costs.
    let error = check(
        "(define (domain d) (:predicates (p)))",
        "(define (problem p) (:domain d) (:goal (p)) (:metric minimize (total-cost)))",
    )
    .expect_err("metric without total-cost");
    assert!(matches!(error, Error::FunctionMisuse { .. }), "{error}");
    // An init value of an undeclared function.
    let error = check(LOGISTICS, "(define (problem p) (:domain logistics) (:objects a b - place) (:init (= (fuel a) 3)) (:goal (and)))")
        .expect_err("undeclared function");
    assert!(matches!(&error, Error::Undefined { name, .. } if name == "fuel"), "{error}");
}
