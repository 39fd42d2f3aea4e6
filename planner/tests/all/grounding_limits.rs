//! Grounding honours the time and memory bounds of [`planner::solve`]: a task whose grounding
//! alone passes the memory bound, or takes far longer than the timeout, ends with OutOfMemory
//! or OutOfTime before any search, and without a task. No wall-clock duration is asserted.

use std::time::Duration;

use planner::{
    error::Source, limits::Limits, parse::parse_pddl, plan::SearchOutcome, search::SearchConfig,
    solve,
};

/// `n`³ ground actions: one action over three free parameters, each adding its own fact.
fn cube(n: usize) -> (planner::Domain, planner::Problem) {
    let domain = "(define (domain cube) (:requirements :typing) (:types obj)
        (:predicates (p ?x ?y ?z - obj))
        (:action a :parameters (?x ?y ?z - obj) :precondition (and) :effect (p ?x ?y ?z)))";
    let objects: Vec<String> = (0..n).map(|i| format!("o{i}")).collect();
    let problem = format!(
        "(define (problem c) (:domain cube) (:objects {} - obj) (:init) (:goal (p o0 o0 o0)))",
        objects.join(" ")
    );
    let d = parse_pddl(&Source::new("d.pddl", domain)).expect("parses").domain.expect("domain");
    let p = parse_pddl(&Source::new("p.pddl", problem)).expect("parses").problem.expect("problem");
    (d, p)
}

#[test]
fn a_memory_bound_grounding_alone_passes_ends_before_the_search() {
    // 216,000 operators and facts: well over 10 MiB of grounding tables.
    let (d, p) = cube(60);
    let limits = Limits::new().with_memory_mb(10);
    let solution = solve(&d, &p, &SearchConfig::satisficing(), &limits).expect("well-defined");
    assert_eq!(solution.result.outcome, SearchOutcome::OutOfMemory);
    assert!(solution.stopped_in_grounding());
    assert_eq!(solution.grounding.operators, 0);
}

#[test]
fn a_timeout_far_below_grounding_time_ends_before_the_search() {
    // A million operators take seconds to ground; the bound is 10 ms.
    let (d, p) = cube(100);
    let limits = Limits::new().with_timeout(Duration::from_millis(10));
    let solution = solve(&d, &p, &SearchConfig::satisficing(), &limits).expect("well-defined");
    assert_eq!(solution.result.outcome, SearchOutcome::OutOfTime);
    assert!(solution.stopped_in_grounding());
}

#[test]
fn within_its_bounds_solve_grounds_and_searches() {
    let (d, p) = cube(4);
    let limits = Limits::new().with_timeout(Duration::from_secs(600)).with_memory_mb(100);
    let solution = solve(&d, &p, &SearchConfig::satisficing(), &limits).expect("well-defined");
    assert_eq!(solution.grounding.operators, 64);
    assert_eq!(solution.result.outcome.plan().map(|plan| plan.cost), Some(1));
}

#[test]
fn the_grounded_task_counts_against_the_searchs_memory_bound() {
    // The task stays in memory while the search runs, so the search gets the bound less the
    // task's size (without this, a process overshot --memory-limit by up to 41%). A bigger task
    // leaves the search less.
    let limits = Limits::new().with_memory_mb(100);
    let left = |n| {
        let (d, p) = cube(n);
        let solution = solve(&d, &p, &SearchConfig::satisficing(), &limits).expect("well-defined");
        assert!(!solution.stopped_in_grounding());
        solution.search_memory_bytes
    };
    let (small, large) = (left(4), left(30));
    assert!(large < small && small < limits.memory_bytes, "{large} < {small} < bound");
    // 27,000 operators, each over 100 bytes of the task.
    assert!(limits.memory_bytes - large > 27_000 * 100, "{large}");
}
