//! Experiment 1 end to end through the CLI (paper 4.2.1, Figure 6): `planner experiment maze1`
//! and `maze2` solve both mazes, each run ending with the object in the goal cell within 2 cm of
//! its centre; `planner run` prints the maze solved.

#![allow(clippy::unwrap_used)] // test helpers unwrap like the tests they serve

use assert_cmd::Command;
use serde_json::Value;

fn planner() -> Command {
    Command::cargo_bin("planner").expect("the planner binary is built by cargo test")
}

/// Runs `planner experiment NAME --runs RUNS --seed 1 --json` and returns its one table.
fn experiment(name: &str, runs: usize) -> Value {
    let output = planner()
        .args(["experiment", name, "--runs", &runs.to_string(), "--seed", "1", "--json"])
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(
        output.status.success(),
        "{name}: exit {:?}\n{stdout}\n{}",
        output.status.code(),
        String::from_utf8_lossy(&output.stderr)
    );
    let tables: Vec<Value> = serde_json::from_str(&stdout).unwrap();
    assert_eq!(tables.len(), 1, "{stdout}");
    tables.into_iter().next().unwrap()
}

/// Every run solved the maze, with the object within 2 cm of the goal cell's centre.
fn assert_solved(name: &str, table: &Value, runs: usize, plan_length: u64) {
    assert_eq!(table["runs"], runs as u64, "{name}");
    let reports = table["reports"].as_array().unwrap();
    let failures: Vec<String> = reports
        .iter()
        .filter(|r| r["goal_reached"] != true)
        .map(|r| format!("seed {}: {}", r["seed"], r["end_reason"]))
        .collect();
    assert!(failures.is_empty(), "{name}: {failures:#?}");
    assert_eq!(table["successes"], runs as u64, "{name}");
    assert_eq!(table["plan_length"], plan_length, "{name}: the paper's action sequence");
    let errors = table["final_errors"].as_array().unwrap();
    assert_eq!(errors.len(), runs, "{name}");
    for (r, e) in reports.iter().zip(errors) {
        let e = e.as_f64().unwrap();
        assert!(
            e < 0.02,
            "{name} seed {}: the object ended {:.1} mm from the centre",
            r["seed"],
            e * 1e3
        );
    }
}

#[test]
fn maze_1_is_solved_with_the_cylinder_within_2_cm_of_the_goal_cell_centre() {
    // Far 2, right 3, close 2, left 1, with the four sets: 12 actions.
    let table = experiment("maze1", 3);
    assert_solved("maze1", &table, 3, 12);
    let plan = table["reports"][0]["initial_plan"].as_array().unwrap();
    assert_eq!(plan[0], "(set-front cylinder)");
    assert_eq!(plan[11], "(push-left cylinder c0_1 c0_2)");
}

#[test]
fn maze_2_is_solved_with_the_cake_within_2_cm_of_the_goal_cell_centre() {
    // Right 2, far 2, right 1, with two sets: 7 actions.
    let table = experiment("maze2", 3);
    assert_solved("maze2", &table, 3, 7);
    let plan = table["reports"][0]["initial_plan"].as_array().unwrap();
    assert_eq!(plan[0], "(push-right cake c0_4 c0_3)");
    assert_eq!(plan[6], "(push-right cake c2_2 c2_1)");
}

#[test]
fn the_human_table_prints_the_maze_solved_and_the_final_error() {
    let output =
        planner().args(["experiment", "maze2", "--runs", "1", "--seed", "2"]).output().unwrap();
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(output.status.success(), "{stdout}");
    assert!(stdout.contains("full task: 1/1"), "{stdout}");
    assert!(stdout.contains("final distance to the goal cell's centre"), "{stdout}");
}
