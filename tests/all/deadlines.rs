//! Time bounds hold in every phase: `plan --timeout` while parsing, grounding and setting up the
//! heuristics of a huge task (exit 23 near the deadline), and `run --max-time` while a
//! perturbation holds the arm still. The bounds below are generous (tests share the machine):
//! twice the timeout, where before the grounding of 20,000 balls ended after 24-27 s and that
//! of 100,000 not in 170 s.

#![allow(clippy::unwrap_used)] // test helpers unwrap like the tests they serve

use std::time::{Duration, Instant};

use assert_cmd::Command;
use predicates::prelude::*;

fn planner() -> Command {
    Command::cargo_bin("planner").expect("the planner binary is built by cargo test")
}

/// `plan --timeout SECONDS` on a gripper task of `balls` balls: exits 23, and within `within`.
fn times_out(balls: usize, seconds: u64, within: Duration) {
    let dir = tempfile::tempdir().unwrap();
    let problem = crate::signals::gripper(dir.path(), balls);
    let started = Instant::now();
    planner()
        .arg("plan")
        .arg(&problem)
        .args(["--timeout", &seconds.to_string()])
        .timeout(within + Duration::from_secs(30))
        .assert()
        .code(23)
        .stderr(predicate::str::contains("out of time"));
    let took = started.elapsed();
    assert!(took < within, "--timeout {seconds} ended after {took:?}");
}

#[test]
fn plan_timeout_holds_while_grounding_20000_balls() {
    times_out(20_000, 10, Duration::from_secs(20));
}

#[test]
fn plan_timeout_holds_while_grounding_100000_balls() {
    times_out(100_000, 10, Duration::from_secs(20));
}

#[test]
fn run_max_time_holds_while_a_perturbation_holds_the_arm() {
    let dir = tempfile::tempdir().unwrap();
    let schedule = dir.path().join("hold.yaml");
    std::fs::write(
        &schedule,
        "perturbations:\n  - when: { at: 0.5 }\n    do: { hold_end_effector: 40 }\n",
    )
    .unwrap();
    let out = planner()
        .arg("run")
        .arg(concat!(env!("CARGO_MANIFEST_DIR"), "/domains/kitchen/heat_croissant.pddl"))
        .args(["--max-time", "5", "--json", "--perturb"])
        .arg(&schedule)
        .assert()
        .code(1)
        .get_output()
        .stdout
        .clone();
    let report: serde_json::Value = serde_json::from_slice(&out).unwrap();
    let sim_time = report["sim_time"].as_f64().unwrap();
    // One control cycle past the bound at most (20 ms), not the hold's 40 s.
    assert!((5.0..5.1).contains(&sim_time), "sim_time {sim_time}: {report:#}");
}
