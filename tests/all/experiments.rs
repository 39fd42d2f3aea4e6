//! `planner experiment` beyond the paper's named experiments: any problem file, and the kitchen
//! in generated layouts (issue 11), with the same table, JSON and exit codes.

use assert_cmd::Command;

fn planner() -> Command {
    Command::cargo_bin("planner").expect("the planner binary is built by cargo test")
}

#[test]
fn a_problem_file_is_an_experiment() {
    let out = planner()
        .args(["experiment", "domains/kitchen/cold_to_pan.pddl", "--runs", "2", "--json"])
        .output()
        .expect("run");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let summaries: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(summaries[0]["name"], "cold_to_pan");
    assert_eq!(summaries[0]["runs"], 2);
    assert_eq!(summaries[0]["successes"], 2);
    // Beside the goal count: replans, each action's first tries, and per skill the share of
    // visited configurations the networks saw (issue 26).
    let first_tries = summaries[0]["first_tries"].as_array().expect("first_tries");
    let grasp = first_tries.iter().find(|t| t["action"] == "grasp").expect("a grasp was tried");
    assert_eq!(grasp["tries"], 2, "one first try per run: {grasp}");
    assert!(grasp["done"].as_u64() <= grasp["tries"].as_u64());
    assert!(summaries[0]["max_replans"].as_u64().is_some());
    let coverage = summaries[0]["coverage"].as_array().expect("coverage");
    let skills: Vec<&str> = coverage.iter().filter_map(|c| c["skill"].as_str()).collect();
    assert!(skills.contains(&"grasp") && skills.contains(&"release"), "{skills:?}");
    for c in coverage {
        let n = |k: &str| c[k].as_u64().unwrap_or_else(|| panic!("{k} in {c}"));
        assert!(n("inferences") > 0 && n("seen_inferences") <= n("inferences"), "{c}");
        assert!(n("seen_configurations") <= n("configurations"), "{c}");
        assert!(n("configurations") <= n("inferences"), "{c}");
    }
    // A problem file that is not there is a bad input, named.
    planner()
        .args(["experiment", "domains/kitchen/no_such_problem.pddl", "--runs", "1"])
        .assert()
        .code(31)
        .stderr(predicates::str::contains("no_such_problem.pddl"));
}

#[test]
fn kitchen_layouts_run_in_generated_kitchens_and_total_their_runs() {
    let out = planner()
        .args(["experiment", "kitchen-layouts", "--layouts", "2", "--runs", "1", "--seed", "1"])
        .output()
        .expect("run");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{stdout}{}", String::from_utf8_lossy(&out.stderr));
    assert!(stdout.contains("layout-1: 1 runs") && stdout.contains("layout-2: 1 runs"), "{stdout}");
    assert!(stdout.contains("all 2 problems: 2/2 runs reached the goal"), "{stdout}");
    for layouts in ["0", "1001"] {
        planner()
            .args(["experiment", "kitchen-layouts", "--layouts", layouts, "--runs", "1"])
            .assert()
            .code(36);
    }
}

/// The kitchen run's report under `--execution MODE`, and its inferences per control cycle.
fn kitchen_run(mode: &str) -> (serde_json::Value, f64) {
    let out = planner()
        .args(["run", "domains/kitchen/heat_croissant.pddl", "--execution", mode, "--json"])
        .output()
        .expect("run");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let actions = report["actions"].as_array().expect("actions");
    let sum = |key: &str| actions.iter().map(|a| a[key].as_u64().expect(key)).sum::<u64>() as f64;
    let rate = sum("movements") / sum("steps");
    (report, rate)
}

#[test]
fn the_papers_execution_runs_the_kitchen_inferring_less_often() {
    // Each inferred movement executed in full, no rim guard: still the paper's task, with
    // fewer inferences per control cycle than re-inferring every cycle.
    let (paper, paper_rate) = kitchen_run("paper");
    let (per_cycle, per_cycle_rate) = kitchen_run("per-cycle");
    assert_eq!(paper["goal_reached"], true);
    assert_eq!(per_cycle["goal_reached"], true);
    assert!(paper_rate < 0.75 * per_cycle_rate, "{paper_rate} vs {per_cycle_rate}");
    planner()
        .args(["run", "domains/kitchen/heat_croissant.pddl", "--execution", "fast"])
        .assert()
        .code(2);
}

#[test]
fn an_experiment_whose_runs_miss_the_goal_exits_1_with_its_table() {
    // The pan is carried off the table in every run: the croissant can never be heated.
    let dir = tempfile::tempdir().expect("a temporary folder");
    let schedule = dir.path().join("pan_away.yaml");
    std::fs::write(
        &schedule,
        "perturbations:\n  - when: { at: 1.0 }\n    do: { move: { object: pan, at: [-5, 3] } }\n",
    )
    .expect("write");
    let out = planner()
        .args(["experiment", "heat-croissant", "--runs", "2", "--perturb"])
        .arg(&schedule)
        .output()
        .expect("run");
    assert_eq!(out.status.code(), Some(1), "{}", String::from_utf8_lossy(&out.stderr));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("full task: 0/2"), "{stdout}");
}

#[test]
fn without_the_neighbour_fallback_a_skill_stalls_where_no_demonstration_was() {
    // The ablation switch: the press from a random start lies outside what the demonstrations
    // visited, so the skill infers nothing there and the run ends without its goal.
    let out = planner()
        .args(["run", "domains/kitchen/heat_croissant.pddl", "--no-fallback", "--json"])
        .output()
        .expect("run");
    assert_eq!(out.status.code(), Some(1), "{}", String::from_utf8_lossy(&out.stderr));
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let reason = report["end_reason"].as_str().expect("end_reason");
    assert!(reason.contains("inferred no movement"), "{reason}");
    // `--fallback none` is the same switch; it cannot be given with --no-fallback.
    let out = planner()
        .args(["run", "domains/kitchen/heat_croissant.pddl", "--fallback", "none", "--json"])
        .output()
        .expect("run");
    let again: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(again["end_reason"], report["end_reason"]);
    planner()
        .args([
            "run",
            "domains/kitchen/heat_croissant.pddl",
            "--fallback",
            "paper",
            "--no-fallback",
        ])
        .assert()
        .code(2);
}

/// The paper's neighbour rule (the mean over ±1 relation bin, issue 26) carries the kitchen's
/// task by itself, and in the mirrored kitchen too now that the grasp and the press are taught on
/// both sides; its run reports what share of each skill's visits the networks saw.
#[test]
fn the_papers_neighbour_rule_carries_the_kitchen_on_both_sides() {
    for problem in ["domains/kitchen/heat_croissant.pddl", "domains/kitchen/mirrored.pddl"] {
        let out = planner()
            .args(["run", problem, "--fallback", "paper", "--json"])
            .output()
            .expect("run");
        assert!(out.status.success(), "{problem}: {}", String::from_utf8_lossy(&out.stderr));
        let report: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
        let coverage = report["coverage"].as_array().expect("coverage");
        let grasp = coverage.iter().find(|c| c["skill"] == "grasp").expect("the grasp ran");
        let share = grasp["seen_inferences"].as_f64().expect("seen")
            / grasp["inferences"].as_f64().expect("inferences");
        // Taught on one side only, the grasp saw 36% of its visits in the mirrored kitchen.
        assert!(share > 0.6, "{problem}: the grasp saw {share:.2} of its visits");
    }
}

/// The repellers (issue 11): in run 3 of the random perturbations (the press taught with closed
/// fingers, issue 33; it was run 115, and 420 before that), the hand is shoved down beside the
/// dish's rim at the end of the grasp; without the rim guard and the repellers the arm then drags
/// the dish off its stove (the run's report lists it under `knocked`), with the repellers it does
/// not.
#[test]
fn the_repellers_keep_a_shoved_arm_from_knocking_the_dish_off_its_stove() {
    let knocked = |extra: &[&str]| {
        let out = planner()
            .args(["run", "domains/kitchen/heat_croissant.pddl", "--perturb", "random"])
            .args(["--seed", "3", "--execution", "unguarded", "--json"])
            .args(extra)
            .output()
            .expect("run");
        let report: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
        report["knocked"].as_array().map(|k| k.len()).unwrap_or(0)
    };
    assert_eq!(knocked(&["--no-repellers"]), 1, "the dish is knocked off without them");
    assert_eq!(knocked(&[]), 0, "the repellers keep it on its stove");
}

#[test]
fn a_built_in_experiment_runs_from_any_folder_and_a_domains_folder_without_it_is_named() {
    let elsewhere = tempfile::tempdir().expect("a scratch folder");
    let out = planner()
        .current_dir(elsewhere.path())
        .args(["experiment", "heat-croissant", "--runs", "1", "--json"])
        .output()
        .expect("run");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let summaries: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(summaries[0]["successes"], 1);
    // A folder given without the maze: the missing problem file is named.
    planner()
        .args(["experiment", "maze1", "--runs", "1", "--domains"])
        .arg(elsewhere.path())
        .assert()
        .code(31)
        .stderr(predicates::str::contains("maze1.pddl"));
}
