//! A* with LM-cut defers each successor's evaluation until it is first taken out, queued under
//! the landmarks it inherits from its parent: the same optimal cost, and on tasks where many
//! successors never come out before the goal, far fewer LM-cut evaluations. The counts are the
//! search's own and deterministic, so the comparison does not depend on the machine.

use std::path::PathBuf;

use planner::{Limits, SearchConfig, ground, load, search};

fn task(path: &str) -> planner::Task {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..").join(path);
    let (d, p) = load(&path, None).expect("loads");
    ground(&d, &p).expect("grounds").0
}

#[test]
fn deferred_evaluation_keeps_the_optimal_cost_with_fewer_evaluations() {
    for (path, cost) in [
        ("domains/logistics/p04.pddl", 38),
        ("domains/elevators/p01.pddl", 28),
        ("domains/transport/p01.pddl", 218),
    ] {
        let t = task(path);
        let eager = SearchConfig { deferred_evaluation: false, ..SearchConfig::optimal() };
        let now = search(&t, &eager, &Limits::default());
        let deferred = search(&t, &SearchConfig::optimal(), &Limits::default());
        let plan = |r: &planner::SearchResult| r.outcome.plan().map(|p| p.cost);
        assert_eq!(plan(&now), Some(cost), "{path}: evaluating when generated");
        assert_eq!(plan(&deferred), Some(cost), "{path}: deferred");
        assert!(
            deferred.stats.evaluated < now.stats.evaluated,
            "{path}: {} evaluations deferred, {} when generated",
            deferred.stats.evaluated,
            now.stats.evaluated
        );
    }
}

/// Logistics p04's figures, as the module doc of `search/eager.rs` gives them.
#[test]
fn logistics_p04_takes_43523_evaluations_instead_of_74111() {
    let t = task("domains/logistics/p04.pddl");
    let eager = SearchConfig { deferred_evaluation: false, ..SearchConfig::optimal() };
    assert_eq!(search(&t, &eager, &Limits::default()).stats.evaluated, 74_111);
    assert_eq!(search(&t, &SearchConfig::optimal(), &Limits::default()).stats.evaluated, 43_523);
}
