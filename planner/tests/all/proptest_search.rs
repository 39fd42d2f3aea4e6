//! Property tests on random small STRIPS tasks with negative preconditions (written as PDDL, so
//! the whole pipeline runs): every plan found validates against the lifted actions; A* is as
//! short as breadth-first search under unit costs; under random costs A* with LM-cut, h_max and
//! no heuristic agree; a task breadth-first search proves unsolvable is unsolvable for all.

use std::fmt::Write as _;

use planner::{
    error::Source,
    ground::ground,
    heuristic::HeuristicKind,
    limits::Limits,
    parse::parse_pddl,
    plan::SearchOutcome,
    search::{SearchAlgorithm, SearchConfig, search},
    validate,
    validate::parse_plan,
};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A random propositional task: `n` facts, `m` actions; costs in 1..=5 when `costs`.
fn random_task(seed: u64, costs: bool) -> (String, String) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let n = rng.random_range(3..=7);
    let m = rng.random_range(2..=8);
    let mut d =
        String::from("(define (domain rnd)\n (:requirements :strips :negative-preconditions");
    if costs {
        d.push_str(" :action-costs");
    }
    d.push_str(")\n (:predicates");
    for f in 0..n {
        let _ = write!(d, " (f{f})");
    }
    d.push(')');
    if costs {
        d.push_str("\n (:functions (total-cost))");
    }
    for a in 0..m {
        let _ = write!(d, "\n (:action a{a} :parameters () :precondition (and");
        for f in 0..n {
            match rng.random_range(0..6) {
                0 => {
                    let _ = write!(d, " (f{f})");
                }
                1 => {
                    let _ = write!(d, " (not (f{f}))");
                }
                _ => {}
            }
        }
        d.push_str(") :effect (and");
        for f in 0..n {
            match rng.random_range(0..5) {
                0 => {
                    let _ = write!(d, " (f{f})");
                }
                1 => {
                    let _ = write!(d, " (not (f{f}))");
                }
                _ => {}
            }
        }
        if costs {
            let _ = write!(d, " (increase (total-cost) {})", rng.random_range(1..=5));
        }
        d.push_str("))");
    }
    d.push_str(")\n");
    let mut p = String::from("(define (problem rnd-p) (:domain rnd)\n (:init");
    for f in 0..n {
        if rng.random_bool(0.4) {
            let _ = write!(p, " (f{f})");
        }
    }
    p.push_str(")\n (:goal (and");
    for f in 0..n {
        match rng.random_range(0..4) {
            0 => {
                let _ = write!(p, " (f{f})");
            }
            1 => {
                let _ = write!(p, " (not (f{f}))");
            }
            _ => {}
        }
    }
    p.push_str("))");
    if costs {
        p.push_str("\n (:metric minimize (total-cost))");
    }
    p.push_str(")\n");
    (d, p)
}

fn config(algorithm: SearchAlgorithm, heuristic: HeuristicKind) -> SearchConfig {
    SearchConfig {
        algorithm,
        heuristic,
        preferred_operators: heuristic == HeuristicKind::Ff,
        bound: None,
        anytime: false,
        cost_type: planner::search::CostType::PlusOne,
        type_based: false,
        deferred_evaluation: true,
    }
}

fn run_all(seed: u64, costs: bool) -> Result<(), TestCaseError> {
    let (dt, pt) = random_task(seed, costs);
    let domain = parse_pddl(&Source::new("d.pddl", dt.clone()))
        .expect("generated domain parses")
        .domain
        .expect("a domain");
    let problem = parse_pddl(&Source::new("p.pddl", pt.clone()))
        .expect("generated problem parses")
        .problem
        .expect("a problem");
    let (task, _) = ground(&domain, &problem).expect("grounds");
    let limits = Limits::default();
    let configs = [
        config(SearchAlgorithm::Bfs, HeuristicKind::Blind),
        config(SearchAlgorithm::Astar, HeuristicKind::Blind),
        config(SearchAlgorithm::Astar, HeuristicKind::Max),
        config(SearchAlgorithm::Astar, HeuristicKind::LmCut),
        SearchConfig {
            deferred_evaluation: false,
            ..config(SearchAlgorithm::Astar, HeuristicKind::LmCut)
        },
        config(SearchAlgorithm::Gbfs, HeuristicKind::Ff),
        config(SearchAlgorithm::Lama, HeuristicKind::Ff),
        config(SearchAlgorithm::EagerGbfs, HeuristicKind::Add),
    ];
    let results: Vec<SearchOutcome> =
        configs.iter().map(|c| search(&task, c, &limits).outcome).collect();
    let solvable = matches!(results[0], SearchOutcome::Solved(_));
    for (c, r) in configs.iter().zip(&results) {
        match r {
            SearchOutcome::Solved(plan) => {
                prop_assert!(solvable, "{:?} solved what BFS did not\n{dt}\n{pt}", c.algorithm);
                let lines = parse_plan(&Source::new("plan", plan.to_ipc())).expect("parses");
                let verdict = validate(&domain, &problem, &lines).expect("validates");
                prop_assert!(verdict.is_valid(), "{c:?}: {:?}\n{dt}\n{pt}", verdict.failure);
                prop_assert_eq!(verdict.cost, plan.cost);
            }
            SearchOutcome::Unsolvable => {
                prop_assert!(!solvable, "{c:?} says unsolvable, BFS solved it\n{dt}\n{pt}")
            }
            other => prop_assert!(false, "{c:?}: unexpected {other:?}"),
        }
    }
    if solvable {
        let cost = |i: usize| results[i].plan().map(|p| p.cost);
        if !costs {
            // Unit costs: the optimal cost is the shortest length, which BFS finds.
            prop_assert_eq!(cost(1), cost(0), "A* blind vs BFS\n{}\n{}", dt, pt);
        }
        prop_assert_eq!(cost(2), cost(1), "A* h_max vs blind\n{}\n{}", dt, pt);
        prop_assert_eq!(cost(3), cost(1), "A* LM-cut vs blind\n{}\n{}", dt, pt);
        prop_assert_eq!(
            cost(4),
            cost(1),
            "A* LM-cut evaluating when generated vs blind\n{}\n{}",
            dt,
            pt
        );
    }
    Ok(())
}

proptest! {
    // Failures are kept beside this file and replayed first.
    #![proptest_config(ProptestConfig {
        cases: 200,
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::default()
    })]

    #[test]
    fn unit_cost_tasks(seed in any::<u64>()) {
        run_all(seed, false)?;
    }

    #[test]
    fn general_cost_tasks(seed in any::<u64>()) {
        run_all(seed, true)?;
    }
}

/// The generator makes both kinds of task, so neither property above is vacuous.
#[test]
fn random_tasks_are_sometimes_solvable_and_sometimes_not() {
    let mut solved = 0;
    let mut unsolvable = 0;
    for seed in 0..200 {
        let (dt, pt) = random_task(seed, false);
        let domain = parse_pddl(&Source::new("d", dt)).expect("parses").domain.expect("domain");
        let problem = parse_pddl(&Source::new("p", pt)).expect("parses").problem.expect("problem");
        let (task, _) = ground(&domain, &problem).expect("grounds");
        match search(&task, &SearchConfig::breadth_first(), &Limits::default()).outcome {
            SearchOutcome::Solved(p) if !p.is_empty() => solved += 1,
            SearchOutcome::Unsolvable => unsolvable += 1,
            _ => {}
        }
    }
    assert!(solved >= 20 && unsolvable >= 20, "solved {solved}, unsolvable {unsolvable}");
}
