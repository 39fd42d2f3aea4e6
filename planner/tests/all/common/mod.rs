//! Helpers shared by the planner's front-end tests.
#![allow(dead_code)]

use planner::{Document, Domain, Error, Problem, error::Source};

/// Parses PDDL text named `test.pddl`.
pub fn parse(text: &str) -> Result<Document, Error> {
    planner::parse::parse_pddl(&Source::new("test.pddl", text))
}

/// Parses PDDL text holding a domain, panicking with the rendered error otherwise.
pub fn domain(text: &str) -> Domain {
    match parse(text) {
        Ok(Document { domain: Some(domain), .. }) => domain,
        Ok(other) => panic!("no domain in {other:?}"),
        Err(error) => panic!("{}", render(&error)),
    }
}

/// Parses PDDL text holding a problem, panicking with the rendered error otherwise.
pub fn problem(text: &str) -> Problem {
    match parse(text) {
        Ok(Document { problem: Some(problem), .. }) => problem,
        Ok(other) => panic!("no problem in {other:?}"),
        Err(error) => panic!("{}", render(&error)),
    }
}

/// Parses and checks a domain (`domain.pddl`) and a problem (`problem.pddl`).
pub fn check(domain_text: &str, problem_text: &str) -> Result<(), Error> {
    let domain_source = Source::new("domain.pddl", domain_text);
    let problem_source = Source::new("problem.pddl", problem_text);
    let domain = planner::parse::parse_pddl(&domain_source)?.domain.expect("a domain");
    planner::check::check_domain(&domain, &domain_source)?;
    let problem = planner::parse::parse_pddl(&problem_source)?.problem.expect("a problem");
    planner::check::check_problem(&domain, &problem, &problem_source)
}

/// An error as the CLI shows it, without colours.
pub fn render(error: &Error) -> String {
    let mut out = String::new();
    miette::GraphicalReportHandler::new_themed(miette::GraphicalTheme::unicode_nocolor())
        .with_width(100)
        .render_report(&mut out, error)
        .expect("rendering to a String cannot fail");
    out
}

/// The error's message and its `line:column`.
pub fn located(error: &Error) -> (String, usize, usize) {
    let location = error.location().unwrap_or_else(|| panic!("no location in {error}"));
    (error.to_string(), location.line, location.column)
}

/// A domain that exercises most of the grammar, for tests that only vary the problem.
pub const LOGISTICS: &str = "
(define (domain logistics)
  (:requirements :strips :typing :action-costs)
  (:types truck - vehicle vehicle place - object city)
  (:constants depot - place)
  (:predicates (at ?v - vehicle ?p - place) (in-city ?p - place ?c - city) (road ?a ?b - place))
  (:functions (total-cost) - number (road-length ?a ?b - place) - number)
  (:action drive
    :parameters (?t - truck ?a ?b - place)
    :precondition (and (at ?t ?a) (road ?a ?b))
    :effect (and (not (at ?t ?a)) (at ?t ?b) (increase (total-cost) (road-length ?a ?b)))))
";
