//! The YAML form: its shape, written by hand as a user would, read into the same AST as PDDL.
//! (In YAML's flow style, `{...}` and `[...]`, a `?variable` must be quoted: `?` is an
//! indicator there. Block style, as `planner convert` writes it, needs no quotes.)

use crate::common;

use planner::{
    Error,
    ast::{Condition, Effect, TypeRef},
    error::Source,
};

const KITCHEN_YAML: &str = r#"
# A hand-written YAML domain: the same AST as the PDDL below.
domain:
  name: Kitchen
  requirements: [strips, typing, negative-preconditions, conditional-effects]
  types:
  - name: food
  - name: container
  - name: pan
    parents: [container]
  predicates:
  - name: in
    parameters:
    - {name: "?f", type: food}
    - {name: "?c", type: [container, pan]}
  - name: hot
    parameters: [{name: "?f", type: food}]
  - name: lit
  actions:
  - name: Heat
    parameters:
    - {name: "?f", type: food}
    - {name: "?p", type: pan}
    precondition:
      and:
      - atom: in ?f ?p
      - atom: lit
      - not: {atom: hot ?f}
    effect:
    - add: hot ?f
    - forall:
        variables: [{name: "?g", type: food}]
        effects:
        - when:
            condition: {atom: in ?g ?p}
            effects: [{add: hot ?g}]
  - name: switch-off
    effect: [{delete: lit}]
"#;

const KITCHEN_PDDL: &str = "
(define (domain kitchen)
  (:requirements :strips :typing :negative-preconditions :conditional-effects)
  (:types food container - object pan - container)
  (:predicates (in ?f - food ?c - (either container pan)) (hot ?f - food) (lit))
  (:action heat
    :parameters (?f - food ?p - pan)
    :precondition (and (in ?f ?p) (lit) (not (hot ?f)))
    :effect (and (hot ?f) (forall (?g - food) (when (in ?g ?p) (hot ?g)))))
  (:action switch-off :effect (not (lit))))";

fn yaml(text: &str) -> Result<planner::Document, Error> {
    planner::yaml::parse_yaml(&Source::new("test.yaml", text))
}

#[test]
fn hand_written_yaml_is_the_same_ast_as_pddl() {
    let from_yaml = yaml(KITCHEN_YAML).expect("valid YAML");
    let from_pddl = common::parse(KITCHEN_PDDL).expect("valid PDDL");
    assert_eq!(from_yaml, from_pddl);
    let domain = from_yaml.domain.expect("a domain");
    assert_eq!(domain.name, "kitchen", "names are lower-cased as in PDDL");
    assert_eq!(domain.predicates[0].parameters[1].ty.names(), ["container", "pan"]);
    assert!(matches!(domain.actions[1].precondition, Condition::True), "absent means true");
    assert!(matches!(domain.actions[0].effect[1], Effect::Forall { .. }));
    planner::check::check_domain(&domain, &Source::new("test.yaml", KITCHEN_YAML)).expect("checks");
}

#[test]
fn problems_and_both_in_one_file() {
    let text = format!(
        "{KITCHEN_YAML}problem:
  name: warm
  domain: kitchen
  objects: [{{name: bread, type: food}}, {{name: p1, type: pan}}]
  init: [{{atom: in bread p1}}, {{atom: lit}}]
  goal: {{atom: hot bread}}
"
    );
    let document = yaml(&text).expect("both");
    let (domain, problem) = (document.domain.expect("domain"), document.problem.expect("problem"));
    planner::check::check_problem(&domain, &problem, &Source::new("test.yaml", text.as_str()))
        .expect("checks");
    assert_eq!(problem.objects[1].ty, TypeRef::single("pan"));
}

#[test]
fn action_costs_in_yaml() {
    let document = yaml(
        "domain:
  name: d
  functions: [{name: total-cost}, {name: len, parameters: [{name: '?a', type: object}]}]
  predicates: [{name: p, parameters: [{name: '?a', type: object}]}]
  actions:
  - name: a
    parameters: [{name: '?a', type: object}]
    effect: [{add: p ?a}, {increase_total_cost: {function: len ?a}}, {increase_total_cost: {number: 2}}]
problem:
  name: q
  domain: d
  objects: [{name: x, type: object}]
  init: [{value: {function: len x, value: 4}}]
  goal: {atom: p x}
  metric: minimize_total_cost
",
    )
    .expect("costs");
    let problem = document.problem.expect("problem");
    assert_eq!(problem.metric, Some(planner::ast::Metric::MinimizeTotalCost));
    assert!(matches!(&problem.init[0], planner::ast::InitFact::Value { value: 4, .. }));
}

#[test]
fn unknown_keys_and_wrong_shapes_are_located() {
    for (text, line) in [
        ("domain:\n  name: d\n  colour: red\n", 3),
        ("domain:\n  name: d\n  actions:\n  - name: a\n    precondition: {nand: []}\n", 5),
        ("problem:\n  name: p\n  domain: d\n", 2),
        ("domain:\n  name: d\n  types: [{name: t, parents: object}]\n", 3),
        ("- just\n- a list\n", 1),
    ] {
        let error = yaml(text).expect_err(text);
        assert!(matches!(error, Error::Yaml { .. }), "{error}");
        assert_eq!(error.location().expect("located").line, line, "{text}: {error}");
    }
}
