//! A* with LM-cut defers each successor's evaluation until it is first taken out, queued under
//! the landmarks it inherits from its parent: the same optimal cost, and on tasks where many
//! successors never come out before the goal, far fewer LM-cut evaluations. The counts are the
//! search's own and deterministic, so the comparison does not depend on the machine.

use std::path::PathBuf;

use planner::{
    ground::ground,
    limits::Limits,
    load,
    search::{SearchConfig, search},
};

fn task(path: &str) -> planner::Task {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..").join(path);
    let (d, p) = load(&path, None).expect("loads");
    ground(&d, &p).expect("grounds").0
}

/// Logistics p04's counts are the ones the module doc of `search/eager.rs` gives.
#[test]
fn deferred_evaluation_keeps_the_optimal_cost_with_fewer_evaluations() {
    for (path, cost, evaluations) in [
        ("domains/logistics/p04.pddl", 38, Some((74_111, 43_523))),
        ("domains/elevators/p01.pddl", 28, None),
        ("domains/transport/p01.pddl", 218, None),
    ] {
        let t = task(path);
        let eager = SearchConfig { deferred_evaluation: false, ..SearchConfig::optimal() };
        let now = search(&t, &eager, &Limits::default());
        let deferred = search(&t, &SearchConfig::optimal(), &Limits::default());
        let plan = |r: &planner::plan::SearchResult| r.outcome.plan().map(|p| p.cost);
        assert_eq!(plan(&now), Some(cost), "{path}: evaluating when generated");
        assert_eq!(plan(&deferred), Some(cost), "{path}: deferred");
        let counts = (now.stats.evaluated, deferred.stats.evaluated);
        assert!(counts.1 < counts.0, "{path}: {counts:?} evaluations (when generated, deferred)");
        if let Some(expected) = evaluations {
            assert_eq!(counts, expected, "{path}");
        }
    }
}
