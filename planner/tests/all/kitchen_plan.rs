//! The paper's kitchen (experiment 3): the optimal plan is the paper's seven steps, and the
//! default satisficing planner finds a valid seven-step plan.

use planner::{
    Domain, Problem,
    error::Source,
    ground::ground,
    limits::Limits,
    parse::parse_pddl,
    search::{SearchConfig, search},
};

fn load(path: &str) -> planner::Document {
    let full = format!("{}/../{path}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&full).expect("test file exists");
    parse_pddl(&Source::new(path, text)).expect("parses")
}

fn kitchen() -> (Domain, Problem) {
    let d = load("domains/kitchen/domain.pddl").domain.expect("a domain");
    let p = load("domains/kitchen/heat_croissant.pddl").problem.expect("a problem");
    (d, p)
}

const PAPER_PLAN: [&str; 7] = [
    "(press-on button stove4)",
    "(grasp croissant dish)",
    "(release croissant pan stove4)",
    "(heat croissant pan stove4)",
    "(grasp croissant pan)",
    "(release croissant dish stove1)",
    "(press-off button stove4)",
];

#[test]
fn optimal_plan_is_the_papers_sequence() {
    let (d, p) = kitchen();
    let (task, _) = ground(&d, &p).expect("grounds");
    let result = search(&task, &SearchConfig::optimal(), &Limits::default());
    let plan = result.outcome.plan().expect("solved");
    let labels: Vec<String> = plan.steps.iter().map(|s| s.label()).collect();
    assert_eq!(labels, PAPER_PLAN);
    assert_eq!(plan.cost, 7);
}

#[test]
fn default_plan_has_seven_steps_and_reaches_the_goal() {
    let (d, p) = kitchen();
    let (task, _) = ground(&d, &p).expect("grounds");
    let result = search(&task, &SearchConfig::satisficing(), &Limits::default());
    let plan = result.outcome.plan().expect("solved");
    assert_eq!(plan.len(), 7);
    let mut state = task.initial_state().clone();
    for s in &plan.steps {
        assert!(task.applicable(&state, s.op));
        state = task.apply(&state, s.op);
    }
    assert!(task.is_goal(&state));
}
