//! Experiment 3 end to end: the kitchen run heats the croissant from random start poses, a
//! forced cold grasp stalls and recovers through a replan, a stove switched off during
//! heating is pressed on again, and a pan that starts off its stove is fetched back first.

#![allow(clippy::unwrap_used)] // test helpers unwrap like the tests they serve

use std::path::Path;

use executor::{
    Executor, RunConfig, experiment::run_seeds, monitor::Step, observer::RunObserver,
    record::RunRecorder, report::ActionOutcome, run::PerturbationSource,
};

const PROBLEM: &str = "domains/kitchen/heat_croissant.pddl";

struct Quiet;
impl RunObserver for Quiet {}

fn kitchen() -> Executor {
    Executor::load(Path::new(PROBLEM), None).expect("the kitchen domain folder loads")
}

#[test]
fn heats_the_croissant_on_at_least_38_of_40_seeds_with_random_start_poses() {
    let executor = kitchen();
    let reports = run_seeds(&executor, &RunConfig::default(), 1000, 40, &|| {}).unwrap();
    let reached = reports.iter().filter(|r| r.goal_reached).count();
    let failures: Vec<String> = reports
        .iter()
        .filter(|r| !r.goal_reached)
        .map(|r| format!("seed {}: {}", r.seed, r.end_reason))
        .collect();
    assert!(reached >= 38, "{reached}/40 reached the goal; failures: {failures:#?}");
    // The paper's plan, in the paper's order.
    assert_eq!(
        reports[0].initial_plan,
        [
            "(press-on button stove4)",
            "(grasp croissant dish)",
            "(release croissant pan stove4)",
            "(heat croissant pan stove4)",
            "(grasp croissant pan)",
            "(release croissant dish stove1)",
            "(press-off button stove4)",
        ]
    );
    for r in reports.iter().filter(|r| r.goal_reached) {
        assert!(r.final_facts.contains(&"(hot croissant)".to_string()), "{:?}", r.final_facts);
        assert!(r.final_facts.contains(&"(in croissant dish)".to_string()));
        assert!(!r.final_facts.contains(&"(lit stove4)".to_string()));
    }
}

#[test]
fn the_same_seed_gives_the_same_run() {
    let executor = kitchen();
    let config = RunConfig { seed: 5, ..RunConfig::default() };
    let a = executor.run(&config, &mut Quiet).unwrap();
    let b = executor.run(&config, &mut Quiet).unwrap();
    assert_eq!(serde_json::to_string(&a).unwrap(), serde_json::to_string(&b).unwrap());
}

#[test]
fn a_forced_cold_grasp_stalls_and_the_run_reaches_the_goal_through_a_replan() {
    let executor = kitchen();
    // The paper's forced grasp: take the croissant out of the pan before it is hot.
    let forced = [
        "(press-on button stove4)",
        "(grasp croissant dish)",
        "(release croissant pan stove4)",
        "(grasp croissant pan)",
        "(release croissant dish stove1)",
        "(press-off button stove4)",
    ];
    let config = RunConfig {
        seed: 3,
        forced_plan: Some(forced.iter().map(|s| Step::parse(s).unwrap()).collect()),
        ..RunConfig::default()
    };
    let report = executor.run(&config, &mut Quiet).unwrap();
    let grasp = report
        .actions
        .iter()
        .find(|a| a.name == "(grasp croissant pan)")
        .expect("the forced grasp was attempted");
    assert_eq!(grasp.outcome, ActionOutcome::Stalled, "{grasp:?}");
    let reason = grasp.reason.as_deref().unwrap_or_default();
    assert!(reason.contains("temperature=cold"), "stall reason: {reason}");
    let replan = report.replans.first().expect("a replan after the stall");
    assert!(replan.cause.contains("(grasp croissant pan) stalled"), "{}", replan.cause);
    assert_eq!(replan.new_plan.first().map(String::as_str), Some("(heat croissant pan stove4)"));
    assert!(report.goal_reached, "{}", report.end_reason);
}

#[test]
fn a_stove_switched_off_during_heating_leads_to_a_replan_that_presses_the_button_again() {
    let executor = kitchen();
    let dir = tempfile::tempdir().unwrap();
    let schedule = dir.path().join("stove-off.yaml");
    std::fs::write(
        &schedule,
        "perturbations:\n  - when: { phase: heat, after: 2.0 }\n    do: { switch_stove: { stove: stove4, lit: false } }\n",
    )
    .unwrap();
    let config = RunConfig {
        seed: 11,
        perturbations: PerturbationSource::File(schedule),
        ..RunConfig::default()
    };
    let report = executor.run(&config, &mut Quiet).unwrap();
    assert_eq!(report.perturbations.len(), 1, "{:?}", report.perturbations);
    let heat = report.actions.iter().find(|a| a.name.starts_with("(heat")).unwrap();
    assert_eq!(heat.outcome, ActionOutcome::Interrupted, "{heat:?}");
    let replan = report.replans.first().expect("a replan after the stove went off");
    assert!(replan.cause.contains("(heat croissant pan stove4) interrupted"), "{}", replan.cause);
    assert_eq!(replan.new_plan.first().map(String::as_str), Some("(press-on button stove4)"));
    let presses = report.actions.iter().filter(|a| a.name == "(press-on button stove4)").count();
    assert_eq!(presses, 2, "the button is pressed on again");
    assert!(report.goal_reached, "{}", report.end_reason);
}

#[test]
fn an_action_cycle_steps_one_skill_by_hand_and_refuses_steps_it_cannot_run() {
    let executor = kitchen();
    let mut cycle = executor.action_cycle("(grasp croissant dish)", 4).unwrap();
    for n in 1..=100 {
        let d = cycle.cycle().unwrap_or_else(|stall| panic!("cycle {n} stalled: {stall}"));
        assert!(d.iter().all(|v| v.is_finite()) && d.norm() > 0.0, "a movement: {d:?}");
        assert!((cycle.time() - 0.02 * n as f64).abs() < 1e-9);
    }
    assert!(!cycle.facts().iter().any(|f| f.to_string() == "(lit stove4)"));
    let unbound = executor.action_cycle("(juggle croissant)", 0).unwrap_err().to_string();
    assert!(unbound.contains("names no bound action"), "{unbound}");
    let wait = executor.action_cycle("(heat croissant pan stove4)", 0).unwrap_err().to_string();
    assert!(wait.contains("`wait` action"), "{wait}");
    let cold = executor.action_cycle("(grasp croissant pan)", 0).unwrap_err().to_string();
    assert!(cold.contains("(in croissant pan)"), "{cold}");
}

#[test]
fn a_pan_knocked_off_its_stove_is_fetched_and_set_on_a_stove_before_the_task() {
    let executor = Executor::load(Path::new("domains/kitchen/pan_knocked_off.pddl"), None).unwrap();
    let reports = run_seeds(&executor, &RunConfig::default(), 1, 4, &|| {}).unwrap();
    for report in &reports {
        assert!(report.goal_reached, "seed {}: {}", report.seed, report.end_reason);
        assert_eq!(report.initial_plan[..2], ["(fetch pan)", "(set-on pan stove4)"]);
        assert!(report.actions[..2].iter().all(|a| a.outcome == ActionOutcome::Done), "{report:?}");
        assert!(report.final_facts.contains(&"(on-stove pan stove4)".to_string()));
    }
}

/// The attachments of a recording, by name: (media type, text).
fn attachments(path: &Path) -> std::collections::BTreeMap<String, (String, String)> {
    let bytes = std::fs::read(path).unwrap();
    let summary = mcap::Summary::read(&bytes).unwrap().expect("a summary section");
    summary
        .attachment_indexes
        .iter()
        .map(|index| {
            let a = mcap::read::attachment(&bytes, index).unwrap();
            (a.name, (a.media_type, String::from_utf8(a.data.into_owned()).unwrap()))
        })
        .collect()
}

#[test]
fn a_recording_names_its_sources_by_their_format_and_writes_the_plans_real_cost() {
    let dir = tempfile::tempdir().unwrap();
    let record = |problem: &str, config: &RunConfig| {
        let executor = Executor::load(Path::new(problem), None).unwrap();
        let path = dir.path().join("run.mcap");
        let mut recorder = RunRecorder::create(&path).unwrap();
        executor.run(config, &mut recorder).unwrap();
        recorder.finish().unwrap();
        attachments(&path)
    };
    let yaml = record("domains/kitchen/heat_croissant.yaml", &RunConfig::default());
    let names: Vec<&str> = yaml.keys().map(String::as_str).collect();
    assert_eq!(names, ["domain.yaml", "plan.txt", "problem.yaml", "report.json"]);
    assert_eq!(yaml["problem.yaml"].0, "application/yaml");
    let domain = std::fs::read_to_string("domains/kitchen/domain.yaml").unwrap();
    assert_eq!(yaml["domain.yaml"].1, domain);
    let plan = &yaml["plan.txt"].1;
    let steps = plan.lines().filter(|l| l.starts_with('(')).count();
    assert_eq!(steps, 7, "{plan}");
    assert!(plan.ends_with("; cost = 7 (unit cost)\n"), "{plan}");

    // A forced plan with a step the task lacks has no cost to state.
    let forced = ["(press-on button stove4)", "(press-on button stove9)"];
    let config = RunConfig {
        forced_plan: Some(forced.iter().map(|s| Step::parse(s).unwrap()).collect()),
        max_replans: 0,
        ..RunConfig::default()
    };
    let pddl = record(PROBLEM, &config);
    assert_eq!(pddl["problem.pddl"].0, "text/x-pddl");
    assert_eq!(pddl["domain.pddl"].0, "text/x-pddl");
    assert!(
        pddl["plan.txt"].1.ends_with("; cost unknown: a step is no action of the problem's task\n")
    );
}
