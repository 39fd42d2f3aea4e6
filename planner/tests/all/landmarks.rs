//! Landmarks, the landmark-count heuristic and the LAMA-style default search: landmark sets and
//! orderings on small hand-checked tasks, h_LM values, valid and deterministic plans on the
//! committed domains (visit-all, elevators and childsnack among them), and the anytime mode
//! never ending dearer than its first plan.

use std::path::PathBuf;

use planner::{
    Plan,
    error::Source,
    ground::ground,
    heuristic::initial_landmark_count,
    landmarks::landmarks,
    limits::Limits,
    load,
    search::{SearchConfig, search, search_reporting},
    validate,
    validate::parse_plan,
};

use crate::common::{domain, problem};

fn path(domain: &str, i: usize) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("../domains/{domain}/p{i:02}.pddl"))
}

/// A robot on the line a - b - c - d; walking is the only action.
const LINE: &str = "(define (domain line) (:requirements :strips)
  (:predicates (at ?x) (link ?x ?y))
  (:action walk :parameters (?x ?y) :precondition (and (at ?x) (link ?x ?y))
    :effect (and (not (at ?x)) (at ?y))))";

const LINE_TO_C: &str = "(define (problem p) (:domain line) (:objects a b c d)
  (:init (at a) (link a b) (link b a) (link b c) (link c b) (link c d) (link d c))
  (:goal (at c)))";

fn names(task: &planner::Task) -> (Vec<String>, Vec<(usize, usize)>) {
    let found = landmarks(task);
    (found.landmarks.iter().map(|l| l.to_string()).collect(), found.orderings)
}

#[test]
fn a_corridor_has_every_cell_on_the_way_as_a_landmark_in_order() {
    let (task, _) = ground(&domain(LINE), &problem(LINE_TO_C)).expect("grounds");
    let (lms, orderings) = names(&task);
    // (at d) is off the way; (at a) holds initially but is needed to leave it.
    assert_eq!(lms, ["(at c)", "(at b)", "(at a)"]);
    assert_eq!(orderings, [(1, 0), (2, 1)]);
    assert_eq!(initial_landmark_count(&task), 2);
}

#[test]
fn a_choice_of_keys_is_a_disjunctive_landmark() {
    let d = domain(
        "(define (domain keys) (:requirements :strips)
          (:predicates (key ?k) (has ?k) (open))
          (:action take :parameters (?k) :precondition (key ?k) :effect (has ?k))
          (:action unlock :parameters (?k) :precondition (has ?k) :effect (open)))",
    );
    let p = problem(
        "(define (problem p) (:domain keys) (:objects k1 k2)
          (:init (key k1) (key k2)) (:goal (open)))",
    );
    let (task, _) = ground(&d, &p).expect("grounds");
    let (lms, orderings) = names(&task);
    assert_eq!(lms, ["(open)", "(has k1) | (has k2)"]);
    assert_eq!(orderings, [(1, 0)]);
    assert_eq!(initial_landmark_count(&task), 2);
}

#[test]
fn a_negative_goal_is_a_landmark_on_the_complement() {
    let d = domain(
        "(define (domain lamp) (:requirements :strips :negative-preconditions)
          (:predicates (on) (done))
          (:action off :parameters () :precondition (on) :effect (not (on)))
          (:action finish :parameters () :precondition (not (on)) :effect (done)))",
    );
    let p = problem("(define (problem p) (:domain lamp) (:init (on)) (:goal (done)))");
    let (task, _) = ground(&d, &p).expect("grounds");
    let (lms, orderings) = names(&task);
    // Switching off needs the lamp on: true initially, and a landmark all the same.
    assert_eq!(lms, ["(done)", "(not (on))", "(on)"]);
    assert_eq!(orderings, [(1, 0), (2, 1)]);
}

fn valid(d: &planner::Domain, p: &planner::Problem, plan: &Plan) -> bool {
    let lines = parse_plan(&Source::new("plan", plan.to_ipc())).expect("parses");
    validate(d, p, &lines).expect("validates").is_valid()
}

#[test]
fn the_default_search_solves_the_committed_domains_validly_and_deterministically() {
    let cases = [
        ("blocksworld", 3),
        ("gripper", 3),
        ("logistics", 3),
        ("transport", 3),
        ("briefcase", 3),
        ("visitall", 3),
        ("elevators", 3),
        ("childsnack", 3),
    ];
    for (name, last) in cases {
        for i in 1..=last {
            let (d, p) = load(&path(name, i), None).expect("loads");
            let (task, _) = ground(&d, &p).expect("grounds");
            let result = search(&task, &SearchConfig::satisficing(), &Limits::default());
            let plan = result.outcome.plan().unwrap_or_else(|| panic!("{name} p{i:02} unsolved"));
            assert!(valid(&d, &p, plan), "{name} p{i:02}: invalid plan");
            let again = search(&task, &SearchConfig::satisficing(), &Limits::default());
            assert_eq!(again.outcome.plan(), Some(plan), "{name} p{i:02}: same plan twice");
        }
    }
}

#[test]
fn anytime_plans_are_valid_and_end_no_dearer_than_the_first() {
    for (name, i) in [("transport", 1), ("elevators", 1)] {
        let (d, p) = load(&path(name, i), None).expect("loads");
        let (task, _) = ground(&d, &p).expect("grounds");
        let config = SearchConfig { anytime: true, ..SearchConfig::satisficing() };
        let mut reported: Vec<Plan> = Vec::new();
        let result =
            search_reporting(&task, &config, &Limits::default(), &mut |p| reported.push(p.clone()));
        let best = result.outcome.plan().unwrap_or_else(|| panic!("{name} p{i:02} unsolved"));
        let first = reported.first().expect("the first plan is reported");
        assert!(best.cost <= first.cost, "{name} p{i:02}: {} > {}", best.cost, first.cost);
        assert_eq!(reported.last(), Some(best), "{name} p{i:02}: the last report is the result");
        assert!(reported.windows(2).all(|w| w[1].cost < w[0].cost), "{name} p{i:02}: not cheaper");
        for plan in &reported {
            assert!(valid(&d, &p, plan), "{name} p{i:02}: invalid plan of cost {}", plan.cost);
        }
        // Without a timeout only a proof ends the rounds: the best plan is then optimal.
        let optimal = search(&task, &SearchConfig::optimal(), &Limits::default());
        let optimal = optimal.outcome.plan().expect("solvable").cost;
        assert_eq!(best.cost, optimal, "{name} p{i:02}: anytime ended above the optimum");
    }
}
