//! The classic domains under `domains/` (blocksworld, gripper, logistics, transport with action
//! costs, briefcase with ADL): every committed problem is solved by the default planner and the
//! plan passes the lifted validator; A* with LM-cut and with h_max agree on the optimal cost.

use std::path::PathBuf;

use planner::{
    error::Source,
    ground::ground,
    heuristic::HeuristicKind,
    limits::Limits,
    load,
    search::{SearchAlgorithm, SearchConfig, search},
    validate,
    validate::{PlanLine, parse_plan},
};

const DOMAINS: [&str; 5] = ["blocksworld", "gripper", "logistics", "transport", "briefcase"];

fn problem(domain: &str, i: usize) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("../domains/{domain}/p{i:02}.pddl"))
}

fn lines(plan: &planner::Plan) -> Vec<PlanLine> {
    let source = Source::new("plan", plan.to_ipc());
    parse_plan(&source).expect("our own plan output parses")
}

#[test]
fn default_planner_solves_every_committed_problem_with_valid_plans() {
    for domain in DOMAINS {
        for i in 1..=5 {
            let path = problem(domain, i);
            let (d, p) = load(&path, None).expect("loads");
            let (task, stats) = ground(&d, &p).expect("grounds");
            assert!(stats.operators > 0, "{domain} p{i:02}: no operators");
            let result = search(&task, &SearchConfig::satisficing(), &Limits::default());
            let plan = result.outcome.plan().unwrap_or_else(|| {
                panic!("{domain} p{i:02}: {:?}", result.outcome);
            });
            let verdict = validate(&d, &p, &lines(plan)).expect("validates");
            assert!(verdict.is_valid(), "{domain} p{i:02}: {:?}", verdict.failure);
            assert_eq!(
                verdict.cost, plan.cost,
                "{domain} p{i:02}: cost as the validator counts it"
            );
        }
    }
}

#[test]
fn optimal_searches_agree_on_small_problems() {
    // Small enough for A* with h_max in a debug build (transport p02 takes minutes).
    let cases =
        [("blocksworld", 2), ("gripper", 2), ("logistics", 1), ("transport", 1), ("briefcase", 2)];
    for (domain, last) in cases {
        for i in 1..=last {
            let (d, p) = load(&problem(domain, i), None).expect("loads");
            let (task, _) = ground(&d, &p).expect("grounds");
            let mut costs = Vec::new();
            for h in [HeuristicKind::LmCut, HeuristicKind::Max] {
                let config = SearchConfig {
                    algorithm: SearchAlgorithm::Astar,
                    heuristic: h,
                    preferred_operators: false,
                    bound: None,
                    anytime: false,
                    cost_type: planner::search::CostType::PlusOne,
                    type_based: false,
                    deferred_evaluation: true,
                };
                let result = search(&task, &config, &Limits::default());
                let plan = result.outcome.plan().expect("solved");
                let verdict = validate(&d, &p, &lines(plan)).expect("validates");
                assert!(verdict.is_valid(), "{domain} p{i:02} {h}: {:?}", verdict.failure);
                costs.push(plan.cost);
            }
            assert_eq!(costs[0], costs[1], "{domain} p{i:02}: LM-cut and h_max optimal costs");
            // The satisficing plan can only be as cheap or dearer.
            let gbfs = search(&task, &SearchConfig::satisficing(), &Limits::default());
            assert!(gbfs.outcome.plan().expect("solved").cost >= costs[0]);
        }
    }
}
