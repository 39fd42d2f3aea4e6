//! The search ends cleanly at its bounds: a tiny memory bound gives OutOfMemory, a tiny timeout
//! OutOfTime, a cost bound below the optimum Incomplete; the IPC output has Fast Downward's form.

use std::path::PathBuf;
use std::time::Duration;

use planner::{
    ground::ground,
    limits::Limits,
    load,
    plan::SearchOutcome,
    search::{SearchConfig, search},
};

fn task(path: &str) -> planner::Task {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..").join(path);
    let (d, p) = load(&path, None).expect("loads");
    ground(&d, &p).expect("grounds").0
}

#[test]
fn memory_bound_ends_the_search() {
    let t = task("domains/logistics/p05.pddl");
    let r = search(&t, &SearchConfig::breadth_first(), &Limits::new().with_memory_mb(1));
    assert_eq!(r.outcome, SearchOutcome::OutOfMemory);
    assert!(r.stats.peak_memory_bytes > 1024 * 1024);
}

#[test]
fn timeout_ends_the_search() {
    let t = task("domains/logistics/p05.pddl");
    let limits = Limits::new().with_timeout(Duration::from_millis(50));
    let r = search(&t, &SearchConfig::breadth_first(), &limits);
    assert_eq!(r.outcome, SearchOutcome::OutOfTime);
}

#[test]
fn cost_bound_below_the_optimum_is_incomplete() {
    let t = task("domains/kitchen/heat_croissant.pddl");
    for mut config in [SearchConfig::satisficing(), SearchConfig::optimal()] {
        config.bound = Some(7);
        assert_eq!(search(&t, &config, &Limits::default()).outcome, SearchOutcome::Incomplete);
        config.bound = Some(8);
        let r = search(&t, &config, &Limits::default());
        assert_eq!(r.outcome.plan().map(|p| p.cost), Some(7));
    }
}

#[test]
fn ipc_output_ends_with_the_cost_line() {
    let t = task("domains/transport/p01.pddl");
    let r = search(&t, &SearchConfig::optimal(), &Limits::default());
    let plan = r.outcome.plan().expect("solved");
    let text = plan.to_ipc();
    assert!(text.ends_with(&format!("; cost = {} (general cost)\n", plan.cost)), "{text}");
    assert_eq!(text.lines().count(), plan.len() + 1);
    assert!(!t.is_unit_cost());
}

/// A blocksworld tower of `n` blocks to be rebuilt upside down: LM-cut evaluations grow with
/// `n`, and A* needs far more of them than any timeout below allows.
fn reversed_tower(n: usize) -> planner::Task {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../domains/blocksworld/domain.pddl");
    let (domain, _) = planner::load::load_document(&path).expect("loads");
    let blocks: Vec<String> = (1..=n).map(|i| format!("b{i}")).collect();
    let mut init = vec!["(handempty)".to_owned(), format!("(ontable b1)"), format!("(clear b{n})")];
    let mut goal = vec![format!("(ontable b{n})")];
    for i in 1..n {
        init.push(format!("(on b{} b{i})", i + 1));
        goal.push(format!("(on b{i} b{})", i + 1));
    }
    let text = format!(
        "(define (problem tower) (:domain blocksworld) (:objects {}) (:init {}) (:goal (and {})))",
        blocks.join(" "),
        init.join(" "),
        goal.join(" ")
    );
    let problem = planner::parse::parse_pddl(&planner::error::Source::new("tower.pddl", text))
        .expect("parses")
        .problem
        .expect("a problem");
    ground(&domain.domain.expect("a domain"), &problem).expect("grounds").0
}

#[test]
fn astar_with_lmcut_stops_at_the_timeout_between_evaluations() {
    // Checked only every 256 expansions, a timeout was overrun by hundreds of LM-cut
    // evaluations; the deadline is now read after each evaluation. A deadline that has passed
    // before the search starts must stop it at its first check, however fast the machine (with
    // 50 ms the incremental LM-cut sometimes solved the 60-block tower in time).
    let t = reversed_tower(60);
    let limits = Limits::new().with_timeout(Duration::from_nanos(1));
    let r = search(&t, &SearchConfig::optimal(), &limits);
    assert_eq!(r.outcome, SearchOutcome::OutOfTime);
    assert!(r.stats.expanded <= 1, "stopped at its first check: {:?}", r.stats);
}
