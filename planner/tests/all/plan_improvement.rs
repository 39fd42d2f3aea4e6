//! The default planner's plan-improvement phase (action elimination, then plan neighbourhood
//! graph search): it never returns a dearer plan than the first one, its plans stay valid, it
//! improves some committed problems, and it is deterministic.

use std::path::PathBuf;

use planner::{
    error::Source,
    ground::ground,
    limits::Limits,
    load,
    search::{SearchConfig, search, search_reporting},
    validate,
    validate::parse_plan,
};

const DOMAINS: [&str; 5] = ["blocksworld", "gripper", "logistics", "transport", "briefcase"];

fn problem(domain: &str, i: usize) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("../domains/{domain}/p{i:02}.pddl"))
}

#[test]
fn improved_plans_are_valid_never_dearer_and_sometimes_cheaper() {
    let mut improved = Vec::new();
    for domain in DOMAINS {
        for i in 1..=3 {
            let (d, p) = load(&problem(domain, i), None).expect("loads");
            let (task, _) = ground(&d, &p).expect("grounds");
            let result = search(&task, &SearchConfig::satisficing(), &Limits::default());
            let plan = result.outcome.plan().expect("solved");
            let first = result.stats.first_plan_cost.expect("the default search improves plans");
            assert!(plan.cost <= first, "{domain} p{i:02}: {} > first plan's {first}", plan.cost);
            if plan.cost < first {
                improved.push(format!("{domain} p{i:02}"));
            }
            let lines = parse_plan(&Source::new("plan", plan.to_ipc())).expect("parses");
            let verdict = validate(&d, &p, &lines).expect("validates");
            assert!(verdict.is_valid(), "{domain} p{i:02}: {:?}", verdict.failure);
            let again = search(&task, &SearchConfig::satisficing(), &Limits::default());
            assert_eq!(again.outcome.plan(), Some(plan), "{domain} p{i:02}: same plan twice");
        }
    }
    assert!(improved.len() >= 3, "only {improved:?} improved");
}

#[test]
fn the_first_plan_is_reported_before_improvement_then_the_cheaper_one() {
    // A caller keeping each report (the CLI writes it to -o) has the first plan even when
    // improvement never returns; the improved plan follows only when it is cheaper.
    let mut seen_improvement = false;
    for domain in DOMAINS {
        for i in 1..=3 {
            let (d, p) = load(&problem(domain, i), None).expect("loads");
            let (task, _) = ground(&d, &p).expect("grounds");
            let mut costs = Vec::new();
            let result = search_reporting(
                &task,
                &SearchConfig::satisficing(),
                &Limits::default(),
                &mut |plan| costs.push(plan.cost),
            );
            let plan = result.outcome.plan().expect("solved");
            let first = result.stats.first_plan_cost.expect("improved");
            let expected = if plan.cost < first { vec![first, plan.cost] } else { vec![first] };
            assert_eq!(costs, expected, "{domain} p{i:02}");
            seen_improvement |= costs.len() == 2;
        }
    }
    assert!(seen_improvement, "no problem was improved, so the second report went untested");
}

#[test]
fn other_searches_have_no_improvement_phase() {
    let (d, p) = load(&problem("gripper", 1), None).expect("loads");
    let (task, _) = ground(&d, &p).expect("grounds");
    for config in [SearchConfig::optimal(), SearchConfig::breadth_first()] {
        let result = search(&task, &config, &Limits::default());
        assert!(result.outcome.plan().is_some());
        assert_eq!(result.stats.first_plan_cost, None);
    }
}
