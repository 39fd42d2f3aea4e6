//! Inputs at the limits: huge files parse or fail fast, deep nesting is refused before it can
//! overflow the stack (on a test thread's small stack, too), and nothing panics.

use planner::{Error, error::Source, parse::MAX_NESTING};

#[test]
fn nesting_up_to_the_limit_parses_and_beyond_is_refused() {
    // `(define (domain d) (:action a :precondition` uses 2 levels.
    let depth = MAX_NESTING - 2;
    let text = format!(
        "(define (domain d) (:predicates (p)) (:action a :precondition {}(p){}))",
        "(not ".repeat(depth - 1),
        ")".repeat(depth - 1)
    );
    planner::parse::parse_pddl(&Source::new("deep.pddl", text)).expect("at the limit");
    for depth in [MAX_NESTING + 1, 100_000] {
        let text = format!("(define (domain d) {}{})", "(".repeat(depth), ")".repeat(depth));
        let error =
            planner::parse::parse_pddl(&Source::new("deep.pddl", text)).expect_err("too deep");
        assert!(matches!(error, Error::TooDeep { max: MAX_NESTING, .. }), "{error}");
    }
}

#[test]
fn deep_yaml_is_refused_without_overflow() {
    let text = format!("problem:\n  goal: {}x{}\n", "[".repeat(1000), "]".repeat(1000));
    let error = planner::yaml::parse_yaml(&Source::new("deep.yaml", text)).expect_err("too deep");
    assert!(matches!(error, Error::Yaml { .. }), "{error}");
    let text = format!(
        "problem:\n  goal:\n{}",
        (0..300).map(|i| format!("{}not:\n", " ".repeat(4 + 2 * i))).collect::<String>()
    );
    let error = planner::yaml::parse_yaml(&Source::new("deep.yaml", text)).expect_err("too deep");
    assert!(matches!(error, Error::Yaml { .. }), "{error}");
}

#[test]
fn a_ten_megabyte_problem_parses() {
    let mut text = String::from("(define (problem big) (:domain d) (:objects");
    for i in 0..1000 {
        text.push_str(&format!(" c{i}"));
    }
    text.push_str(")\n (:init\n");
    let mut facts = 0;
    while text.len() < 10 * 1024 * 1024 {
        text.push_str(&format!("  (road c{} c{})\n", facts % 1000, (facts * 7) % 1000));
        facts += 1;
    }
    text.push_str(" )\n (:goal (road c1 c2)))\n");
    let document = planner::parse::parse_pddl(&Source::new("big.pddl", text)).expect("parses");
    assert_eq!(document.problem.expect("a problem").init.len(), facts);
}

#[test]
fn ten_megabytes_of_garbage_fail_fast() {
    // Balanced but meaningless: the grammar fails at the first token it cannot use.
    let unit = "(x y (z) ?w 12 -) ";
    let text = unit.repeat(10 * 1024 * 1024 / unit.len());
    let error = planner::parse::parse_pddl(&Source::new("junk.pddl", text)).expect_err("junk");
    assert!(matches!(error, Error::Syntax { .. }), "{error}");
    let location = error.location().expect("located");
    assert_eq!((location.line, location.column), (1, 2), "at `x`, where `define` was expected");
    // Ten megabytes of one unclosed parenthesis after another.
    let text = "(".repeat(10 * 1024 * 1024);
    let error = planner::parse::parse_pddl(&Source::new("open.pddl", text)).expect_err("open");
    assert!(matches!(error, Error::TooDeep { .. }), "{error}");
}

#[test]
fn a_long_chain_of_types_is_checked_without_recursion() {
    // t0 - t1 - ... - t199999 - t0: a cycle found by an iterative search.
    let n = 200_000;
    let types = (0..n)
        .map(|i| planner::ast::TypeDecl {
            name: format!("t{i}"),
            parents: vec![format!("t{}", (i + 1) % n)],
            span: planner::ast::Span::UNKNOWN,
        })
        .collect();
    let domain = planner::Domain {
        name: "chain".into(),
        requirements: vec![],
        types,
        constants: vec![],
        predicates: vec![],
        functions: vec![],
        actions: vec![],
        derived: vec![],
        span: planner::ast::Span::UNKNOWN,
    };
    let error = planner::check::check_domain(
        &domain,
        &Source::new("chain.yaml", "domain:\n  name: chain\n"),
    )
    .expect_err("a cycle");
    assert!(
        matches!(&error, Error::TypeCycle { cycle, .. } if cycle.starts_with("t0 - t1 - ")),
        "{error}"
    );
}

/// An error as the CLI shows it (miette's graphical handler, no colours).
fn rendered(error: &Error) -> String {
    let mut out = String::new();
    miette::GraphicalReportHandler::new_themed(miette::GraphicalTheme::unicode_nocolor())
        .render_report(&mut out, error)
        .expect("renders");
    out
}

#[test]
fn an_error_far_along_a_long_line_shows_a_bounded_window_and_its_true_column() {
    // Past column 65,535 miette's caret padding panicked, and the whole line was echoed.
    for pad in [70_000, 10_000_000] {
        let text = format!("(define (domain d) (:predicates (p)){} @)", " ".repeat(pad));
        let error =
            planner::parse::parse_pddl(&Source::new("long.pddl", text)).expect_err("syntax");
        let column = pad + 38; // the `@`
        let location = error.location().expect("located");
        assert_eq!((location.line, location.column), (1, column));
        let shown = rendered(&error);
        assert!(shown.contains(&format!("long.pddl:1:{column}")), "{shown}");
        assert!(shown.len() < 4_000, "{} bytes shown", shown.len());
    }
}

#[test]
fn a_long_line_beside_the_error_line_is_not_echoed() {
    let text = format!("(define (domain d) (:predicates (p))\n; {}\n @)", "x".repeat(100_000));
    let error = planner::parse::parse_pddl(&Source::new("long.pddl", text)).expect_err("syntax");
    let shown = rendered(&error);
    assert!(shown.contains("long.pddl:3:2"), "{shown}");
    assert!(shown.len() < 4_000, "{} bytes shown", shown.len());
}
