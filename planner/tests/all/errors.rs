//! Every kind of bad input gives its own clear error: the file, line and column, the source line
//! with a caret, and what was expected. Snapshots of the rendered reports (no colours) are in
//! `snapshots/`; `cargo insta review` updates them.

use crate::common;

use common::render;
use planner::{Error, error::Source};

const DOMAIN: &str = "(define (domain kitchen)
  (:requirements :strips :typing)
  (:types food container)
  (:constants dish - container)
  (:predicates (in ?f - food ?c - container) (hot ?f - food) (lit))
  (:action heat
    :parameters (?f - food)
    :precondition (and (in ?f dish) (lit))
    :effect (hot ?f)))
";

const PROBLEM: &str = "(define (problem warm)
  (:domain kitchen)
  (:objects croissant - food)
  (:init (in croissant dish) (lit))
  (:goal (hot croissant)))
";

/// The rendered error for a PDDL domain text (checked) named `domain.pddl`.
fn domain_error(text: &str) -> String {
    let source = Source::new("domain.pddl", text);
    let error = planner::parse::parse_pddl(&source)
        .and_then(|document| {
            let domain = document.domain.expect("a domain");
            planner::check::check_domain(&domain, &source)
        })
        .expect_err("the domain is wrong");
    render(&error)
}

/// The rendered error for a problem text named `problem.pddl`, over the domain `DOMAIN`.
fn problem_error(text: &str) -> String {
    render(&common::check(DOMAIN, text).expect_err("the problem is wrong"))
}

fn yaml_error(text: &str) -> String {
    let source = Source::new("domain.yaml", text);
    let error = planner::yaml::parse_yaml(&source)
        .and_then(|document| {
            let domain = document.domain.expect("a domain");
            planner::check::check_domain(&domain, &source)
        })
        .expect_err("the YAML is wrong");
    render(&error)
}

#[test]
fn the_fixtures_are_valid() {
    common::check(DOMAIN, PROBLEM).expect("valid");
}

#[test]
fn empty_file() {
    insta::assert_snapshot!(render(
        &planner::parse::parse_pddl(&Source::new("empty.pddl", "")).expect_err("empty")
    ));
    let error = planner::parse::parse_pddl(&Source::new("c.pddl", "; only a comment\n\n"))
        .expect_err("blank");
    assert!(matches!(error, Error::Empty { .. }));
    let error = planner::yaml::parse_yaml(&Source::new("e.yaml", "# nothing\n---\n"))
        .expect_err("blank yaml");
    assert!(matches!(error, Error::Empty { .. }));
}

#[test]
fn binary_garbage() {
    let dir = std::env::temp_dir().join(format!("planner-errors-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join("garbage.pddl");
    let mut bytes = b"(define (domain d)".to_vec();
    bytes.extend((0..=255u8).cycle().skip(128).take(4096));
    std::fs::write(&path, &bytes).expect("write");
    let error = planner::load::load_document(&path).expect_err("binary");
    assert!(matches!(error, Error::NotText { offset: 18, .. }), "{error}");
    let rendered = render(&error).replace(&dir.display().to_string(), "[tmp]");
    let _ = std::fs::remove_dir_all(&dir);
    insta::assert_snapshot!(rendered);
    // Valid UTF-8 that is not PDDL is a syntax error, not a crash.
    let error = planner::parse::parse_pddl(&Source::new("x.pddl", "\u{0}\u{1}(define\u{7f}"))
        .expect_err("control bytes");
    assert!(matches!(error, Error::Unbalanced { .. } | Error::Syntax { .. }), "{error}");
}

#[test]
fn unclosed_parenthesis() {
    insta::assert_snapshot!(domain_error(
        &DOMAIN.replace("(lit))\n  (:action", "(lit)\n  (:action")
    ));
}

#[test]
fn extra_closing_parenthesis() {
    insta::assert_snapshot!(domain_error(&DOMAIN.replace("(hot ?f)))", "(hot ?f))))")));
}

#[test]
fn nesting_too_deep() {
    let deep = format!(
        "(define (domain d) (:action a :precondition {}(p){}))",
        "(not ".repeat(100),
        ")".repeat(100)
    );
    insta::assert_snapshot!(domain_error(&deep));
}

#[test]
fn syntax_error() {
    insta::assert_snapshot!(domain_error(
        &DOMAIN.replace(":effect (hot ?f)", ":effect (hot ?f) :cost 3")
    ));
}

#[test]
fn syntax_error_in_a_condition() {
    insta::assert_snapshot!(domain_error(
        &DOMAIN.replace("(and (in ?f dish) (lit))", "(and (in ?f dish) 42)")
    ));
}

#[test]
fn problem_without_goal() {
    insta::assert_snapshot!(problem_error(&PROBLEM.replace("\n  (:goal (hot croissant))", "")));
}

#[test]
fn unsupported_requirement() {
    insta::assert_snapshot!(domain_error(&DOMAIN.replace(":typing", ":typing :durative-actions")));
}

#[test]
fn unknown_requirement() {
    insta::assert_snapshot!(domain_error(&DOMAIN.replace(":typing", ":typnig")));
}

#[test]
fn unsupported_numeric_effect() {
    insta::assert_snapshot!(domain_error(
        &DOMAIN.replace(":effect (hot ?f)", ":effect (and (hot ?f) (assign (heat) 3))")
    ));
}

#[test]
fn undefined_type() {
    insta::assert_snapshot!(domain_error(&DOMAIN.replace("(hot ?f - food)", "(hot ?f - pastry)")));
}

#[test]
fn undefined_predicate() {
    insta::assert_snapshot!(domain_error(&DOMAIN.replace(":effect (hot ?f)", ":effect (warm ?f)")));
}

#[test]
fn undefined_constant() {
    insta::assert_snapshot!(domain_error(&DOMAIN.replace("(in ?f dish)", "(in ?f plate)")));
}

#[test]
fn undefined_object() {
    insta::assert_snapshot!(problem_error(
        &PROBLEM.replace("(:goal (hot croissant))", "(:goal (hot bagel))")
    ));
}

#[test]
fn unbound_variable() {
    insta::assert_snapshot!(domain_error(&DOMAIN.replace(":effect (hot ?f)", ":effect (hot ?g)")));
}

#[test]
fn unbound_variable_in_init() {
    insta::assert_snapshot!(problem_error(&PROBLEM.replace("(in croissant dish)", "(in ?x dish)")));
}

#[test]
fn wrong_arity() {
    insta::assert_snapshot!(domain_error(
        &DOMAIN.replace("(and (in ?f dish) (lit))", "(and (in ?f) (lit))")
    ));
}

#[test]
fn duplicate_predicate() {
    insta::assert_snapshot!(domain_error(&DOMAIN.replace("(lit))", "(lit) (hot ?x))")));
}

#[test]
fn duplicate_action() {
    insta::assert_snapshot!(domain_error(&DOMAIN.replace(
        "  (:action heat",
        "  (:action heat :parameters () :effect (lit))\n  (:action heat"
    )));
}

#[test]
fn duplicate_type() {
    insta::assert_snapshot!(domain_error(
        &DOMAIN.replace("(:types food container)", "(:types food container food)")
    ));
}

#[test]
fn duplicate_object() {
    insta::assert_snapshot!(problem_error(
        &PROBLEM
            .replace("croissant - food)", "croissant bagel - food\n             croissant - food)")
    ));
}

#[test]
fn duplicate_parameter() {
    insta::assert_snapshot!(domain_error(
        &DOMAIN.replace(":parameters (?f - food)", ":parameters (?f - food ?f - food)")
    ));
}

#[test]
fn type_cycle() {
    insta::assert_snapshot!(domain_error(
        &DOMAIN
            .replace("(:types food container)", "(:types food - pastry pastry - food container)")
    ));
}

#[test]
fn problem_for_another_domain() {
    insta::assert_snapshot!(problem_error(
        &PROBLEM.replace("(:domain kitchen)", "(:domain bakery)")
    ));
}

#[test]
fn wrong_type() {
    insta::assert_snapshot!(problem_error(
        &PROBLEM.replace("(in croissant dish)", "(in dish croissant)")
    ));
}

#[test]
fn function_misuse() {
    let text = DOMAIN
        .replacen("(lit))\n", "(lit))\n  (:functions (total-cost) - number)\n", 1)
        .replace(":effect (hot ?f)", ":effect (and (hot ?f) (increase (total-cost) (total-cost)))");
    insta::assert_snapshot!(domain_error(&text));
}

#[test]
fn yaml_syntax_error() {
    insta::assert_snapshot!(yaml_error("domain:\n  name: kitchen\n  predicates: [name: in\n"));
}

#[test]
fn yaml_unknown_field() {
    insta::assert_snapshot!(yaml_error(
        "domain:\n  name: kitchen\n  predicates:\n  - name: lit\n    arity: 0\n"
    ));
}

#[test]
fn yaml_bad_atom() {
    insta::assert_snapshot!(yaml_error(
        "domain:\n  name: kitchen\n  predicates:\n  - name: lit\n  actions:\n  - name: on\n    effect:\n    - add: \"(lit\"\n"
    ));
}

#[test]
fn yaml_undefined_predicate_is_located_by_name() {
    insta::assert_snapshot!(yaml_error(
        "domain:\n  name: kitchen\n  predicates:\n  - name: lit\n  actions:\n  - name: on\n    effect:\n    - add: lot\n"
    ));
}

#[test]
fn yaml_invalid_name() {
    insta::assert_snapshot!(yaml_error("domain:\n  name: my kitchen\n"));
}

#[test]
fn domain_not_found() {
    let dir = std::env::temp_dir().join(format!("planner-nodomain-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join("p01.pddl");
    std::fs::write(&path, PROBLEM).expect("write");
    let error = planner::load(&path, None).expect_err("no domain");
    let rendered = render(&error).replace(&dir.display().to_string(), "[tmp]");
    // Found once a candidate exists: `p01-domain.pddl`, Fast Downward's second choice.
    std::fs::write(dir.join("p01-domain.pddl"), DOMAIN).expect("write");
    let loaded = planner::load(&path, None);
    let _ = std::fs::remove_dir_all(&dir);
    loaded.expect("p01-domain.pddl is found");
    insta::assert_snapshot!(rendered);
}

#[test]
fn a_domain_where_a_problem_is_expected() {
    let dir = std::env::temp_dir().join(format!("planner-noproblem-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join("domain.pddl");
    std::fs::write(&path, DOMAIN).expect("write");
    let error = planner::load(&path, None).expect_err("no problem");
    let _ = std::fs::remove_dir_all(&dir);
    insta::assert_snapshot!(render(&error).replace(&dir.display().to_string(), "[tmp]"));
}

#[test]
fn yaml_duplicate_points_at_the_second_declaration() {
    insta::assert_snapshot!(yaml_error(
        "domain:\n  name: kitchen\n  predicates:\n  - name: lit\n  - name: hot\n  - name: lit\n"
    ));
}

#[test]
fn yaml_wrong_arity_points_at_the_use_not_the_declaration() {
    insta::assert_snapshot!(yaml_error(
        "domain:\n  name: kitchen\n  predicates:\n  - name: lit\n  actions:\n  - name: on\n    effect:\n    - add: lit extra\n"
    ));
}
