//! Experiment 2: the paper's two perturbation tests (Figure 9). The skills absorb the moved
//! croissant and pan and the pushed end-effector themselves: the run reaches the goal without
//! replanning the perturbed grasp or release (a stall of another action may still replan).

#![allow(clippy::unwrap_used)] // test helpers unwrap like the tests they serve

use std::path::Path;

use executor::{Executor, RunConfig, observer::RunObserver, run::PerturbationSource};

struct Quiet;
impl RunObserver for Quiet {}

/// No replan came from the perturbed actions.
fn absorbed(report: &executor::RunReport) -> bool {
    report.replans.iter().all(|r| !r.cause.contains("(grasp") && !r.cause.contains("(release"))
}

/// The paper's test under `schedule`: test 1 takes the croissant to the pan (`cold_to_pan`),
/// test 2 grasps it (`grasp_croissant`), so that only a completed grasp reaches its goal.
fn run_test(problem: &str, schedule: &str) -> executor::RunReport {
    let path = format!("domains/kitchen/{problem}.pddl");
    let executor = Executor::load(Path::new(&path), None).unwrap();
    let config = RunConfig {
        seed: 2,
        perturbations: PerturbationSource::Named(schedule.to_string()),
        ..RunConfig::default()
    };
    executor.run(&config, &mut Quiet).unwrap()
}

#[test]
fn croissant_moved_during_the_grasp_and_pan_moved_during_the_release() {
    let report = run_test("cold_to_pan", "croissant-and-pan-moved");
    assert_eq!(report.perturbations.len(), 2, "{:#?}", report.perturbations);
    assert!(report.goal_reached, "{}", report.end_reason);
    assert!(absorbed(&report), "absorbed by the skills: {:#?}", report.replans);
    assert!(report.final_facts.contains(&"(in croissant pan)".to_string()));
}

#[test]
fn end_effector_displaced_and_croissant_moved_twice_during_one_grasp() {
    let report = run_test("grasp_croissant", "displaced-and-moved-twice");
    assert_eq!(report.perturbations.len(), 5, "{:#?}", report.perturbations);
    assert!(report.goal_reached, "{}", report.end_reason);
    assert!(absorbed(&report), "absorbed by the skills: {:#?}", report.replans);
    let grasp = report.actions.iter().find(|a| a.name == "(grasp croissant dish)").unwrap();
    assert_eq!(grasp.outcome, executor::report::ActionOutcome::Done);
    assert!(report.final_facts.contains(&"(holding croissant)".to_string()));
}

/// Runs the heat-croissant problem under a schedule file written from `yaml`.
fn heat_croissant_with(yaml: &str, seed: u64) -> executor::RunReport {
    let dir = tempfile::tempdir().unwrap();
    let schedule = dir.path().join("schedule.yaml");
    std::fs::write(&schedule, yaml).unwrap();
    let executor = Executor::load(Path::new("domains/kitchen/heat_croissant.pddl"), None).unwrap();
    let config =
        RunConfig { seed, perturbations: PerturbationSource::File(schedule), ..Default::default() };
    executor.run(&config, &mut Quiet).unwrap()
}

#[test]
fn a_croissant_knocked_onto_a_bare_stove_is_picked_up_after_a_replan() {
    let report = heat_croissant_with(
        "perturbations:\n  - when: { phase: press-on, after: 0.3 }\n    \
         do: { move: { object: croissant, onto: stove2 } }\n",
        6,
    );
    assert_eq!(report.perturbations.len(), 1, "{:#?}", report.perturbations);
    let replan = report.replans.first().expect("a replan once the croissant left the dish");
    assert!(replan.cause.contains("(in croissant dish)"), "{}", replan.cause);
    assert!(replan.new_plan.contains(&"(pick croissant)".to_string()), "{:?}", replan.new_plan);
    let pick = report.actions.iter().find(|a| a.name == "(pick croissant)").unwrap();
    assert_eq!(pick.outcome, executor::report::ActionOutcome::Done);
    assert!(report.goal_reached, "{}", report.end_reason);
}

/// `pick` reuses the grasp's from-dish effect, taught with cold, warm and hot food (issue 26):
/// a croissant knocked out of the pan while it heats (warm) or out of the dish at the end (hot)
/// is picked up and the task goes on. Taught with cold food only, both stalled ("state
/// `temperature` = `warm` was never demonstrated").
#[test]
fn warm_or_hot_food_knocked_onto_the_table_is_picked_up() {
    for when in ["{ at: 13.0 }", "{ phase: press-off, after: 0.1 }"] {
        let report = heat_croissant_with(
            &format!(
                "perturbations:\n  - when: {when}\n    \
                 do: {{ move: {{ object: croissant, at: [0.60, 0.05] }} }}\n"
            ),
            0,
        );
        assert_eq!(report.perturbations.len(), 1, "{when}: {:#?}", report.perturbations);
        let picks: Vec<_> =
            report.actions.iter().filter(|a| a.name == "(pick croissant)").collect();
        assert!(
            !picks.is_empty(),
            "{when}: the replan picks the croissant up: {:#?}",
            report.actions
        );
        assert!(
            picks.iter().all(|a| a.outcome == executor::report::ActionOutcome::Done),
            "{when}: {picks:#?}"
        );
        assert!(report.goal_reached, "{when}: {}", report.end_reason);
    }
}

/// A container moved off its stove is taken by its handle (`fetch`, measured to the handle)
/// and set down on a free stove (`set-on`, measured from the carried container), both taught by
/// teaching files; then the task goes on.
#[test]
fn a_pan_moved_off_its_stove_is_fetched_and_set_down_after_a_replan() {
    for (seed, at) in [(3, "[0.45, -0.62]"), (4, "[0.88, -0.30]")] {
        let report = heat_croissant_with(
            &format!(
                "perturbations:\n  - when: {{ phase: grasp, after: 0.2 }}\n    \
                 do: {{ move: {{ object: pan, at: {at} }} }}\n"
            ),
            seed,
        );
        assert_eq!(report.perturbations.len(), 1, "{:#?}", report.perturbations);
        let replan = report.replans.first().expect("a replan once the pan left its stove");
        assert!(replan.new_plan.iter().any(|s| s == "(fetch pan)"), "{:?}", replan.new_plan);
        for action in ["(fetch pan)", "(set-on pan "] {
            let done = report.actions.iter().any(|a| {
                a.name.starts_with(action) && a.outcome == executor::report::ActionOutcome::Done
            });
            assert!(done, "{action} done at {at}: {:#?}", report.actions);
        }
        assert!(report.goal_reached, "{at}: {}", report.end_reason);
    }
}

#[test]
fn a_step_whose_skill_has_no_data_is_not_planned_again_in_the_same_state() {
    // Stove 1 lit under the dish and the cold croissant dropped into the pan: the shortest plan
    // takes it out of the pan cold to heat it in the dish, which the grasp skill was never shown.
    let report = heat_croissant_with(
        "perturbations:\n  - when: { phase: press-on, after: 0.2 }\n    \
         do: { switch_stove: { stove: stove1, lit: true } }\n  \
         - when: { phase: press-on, after: 0.4 }\n    \
         do: { move: { object: croissant, onto: stove4 } }\n",
        5,
    );
    let stalls: Vec<&executor::report::ActionReport> = report
        .actions
        .iter()
        .filter(|a| {
            a.name == "(grasp croissant pan)"
                && a.outcome == executor::report::ActionOutcome::Stalled
        })
        .collect();
    assert!(!stalls.is_empty(), "{:#?}", report.actions);
    assert!(stalls.iter().all(|a| a.reason.as_deref().unwrap_or("").contains("temperature=cold")));
    // Each stall banned the grasp in its state, so no two replans repeat a stalled state's plan.
    let after: Vec<&Vec<String>> = report.replans.iter().skip(1).map(|r| &r.new_plan).collect();
    assert!(after.windows(2).all(|w| w[0] != w[1]), "{after:#?}");
    assert!(report.replans.len() < 5, "{:#?}", report.replans);
    assert!(report.goal_reached, "{}", report.end_reason);
    let heat = report.actions.iter().find(|a| a.name.starts_with("(heat")).unwrap();
    assert_eq!(heat.name, "(heat croissant pan stove4)");
}
