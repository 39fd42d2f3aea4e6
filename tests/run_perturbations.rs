//! Experiment 2: the paper's two perturbation tests (Figure 9). The skills absorb the moved
//! croissant and pan and the pushed end-effector themselves: the run reaches the goal without
//! replanning the perturbed grasp or release (a stall of another action may still replan).

#![allow(clippy::unwrap_used)] // test helpers unwrap like the tests they serve

use std::path::Path;

use executor::{Executor, PerturbationSource, RunConfig, RunObserver};

struct Quiet;
impl RunObserver for Quiet {}

/// No replan came from the perturbed actions.
fn absorbed(report: &executor::RunReport) -> bool {
    report.replans.iter().all(|r| !r.cause.contains("(grasp") && !r.cause.contains("(release"))
}

fn run_test(schedule: &str) -> executor::RunReport {
    let executor = Executor::load(Path::new("domains/kitchen/cold_to_pan.pddl"), None).unwrap();
    let config = RunConfig {
        seed: 2,
        perturbations: PerturbationSource::Named(schedule.to_string()),
        ..RunConfig::default()
    };
    executor.run(&config, &mut Quiet).unwrap()
}

#[test]
fn croissant_moved_during_the_grasp_and_pan_moved_during_the_release() {
    let report = run_test("croissant-and-pan-moved");
    assert_eq!(report.perturbations.len(), 2, "{:#?}", report.perturbations);
    assert!(report.goal_reached, "{}", report.end_reason);
    assert!(absorbed(&report), "absorbed by the skills: {:#?}", report.replans);
    assert!(report.final_facts.contains(&"(in croissant pan)".to_string()));
}

#[test]
fn end_effector_displaced_and_croissant_moved_twice_during_one_grasp() {
    let report = run_test("displaced-and-moved-twice");
    assert_eq!(report.perturbations.len(), 5, "{:#?}", report.perturbations);
    assert!(report.goal_reached, "{}", report.end_reason);
    assert!(absorbed(&report), "absorbed by the skills: {:#?}", report.replans);
    let grasp = report.actions.iter().find(|a| a.name == "(grasp croissant dish)").unwrap();
    assert_eq!(grasp.outcome, executor::Outcome::Done);
}
