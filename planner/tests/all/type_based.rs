//! Type-based exploration in the default search: on a childsnack task whose dead ends (too few
//! gluten-free sandwiches left for the allergic children) the delete relaxation cannot see, the
//! alternation without it sinks its memory into the plateau below the first wrong serve; with it,
//! the search plans in a few MiB, and the same plan on every run.

use std::path::PathBuf;

use planner::{
    ground::ground,
    limits::Limits,
    load,
    plan::SearchOutcome,
    search::{SearchConfig, search},
};

fn childsnack_p05() -> planner::Task {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../domains/childsnack/p05.pddl");
    let (d, p) = load(&path, None).expect("loads");
    ground(&d, &p).expect("grounds").0
}

/// The bound is counted in bytes, not seconds, so the comparison does not depend on the machine:
/// without the list the search holds over 100 MiB after 8 s of release build and no plan; with
/// it, it plans holding under 5 MiB.
#[test]
fn type_based_list_solves_a_dead_end_heavy_childsnack() {
    let t = childsnack_p05();
    let limits = Limits::new().with_memory_mb(16);
    let without = SearchConfig { type_based: false, ..SearchConfig::satisficing() };
    assert_eq!(search(&t, &without, &limits).outcome, SearchOutcome::OutOfMemory);
    let with = search(&t, &SearchConfig::satisficing(), &limits);
    let plan = with.outcome.plan().expect("solved under 16 MiB");
    assert!(plan.steps.len() >= 11 * 3, "makes, puts on a tray and serves 11 sandwiches");
}

/// The random buckets come from a constant seed: two runs give the same plan.
#[test]
fn type_based_search_is_deterministic() {
    let t = childsnack_p05();
    let run = || {
        let r = search(&t, &SearchConfig::satisficing(), &Limits::default());
        (
            r.outcome.plan().map(|p| p.steps.iter().map(|s| s.label()).collect::<Vec<_>>()),
            r.stats.expanded,
        )
    };
    let first = run();
    assert!(first.0.is_some());
    assert_eq!(first, run());
}
