//! `planner convert`: PDDL <-> YAML through the CLI, and its exit codes (0, 31, 34, 36).

use std::path::{Path, PathBuf};

use assert_cmd::Command;
use predicates::prelude::*;

fn planner() -> Command {
    Command::cargo_bin("planner").expect("the planner binary is built by cargo test")
}

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

#[test]
fn pddl_to_yaml_on_stdout_matches_the_committed_twin() {
    let expected = std::fs::read_to_string(repo("domains/kitchen/domain.yaml")).expect("twin");
    planner()
        .arg("convert")
        .arg(repo("domains/kitchen/domain.pddl"))
        .assert()
        .success()
        .stdout(predicate::eq(expected));
}

#[test]
fn yaml_back_to_pddl_plans_the_same_seven_steps() {
    let dir = tempfile::tempdir().expect("tempdir");
    let domain = dir.path().join("domain.pddl");
    let problem = dir.path().join("heat_croissant.pddl");
    planner()
        .args(["convert", "-o"])
        .arg(&domain)
        .arg(repo("domains/kitchen/domain.yaml"))
        .assert()
        .success();
    planner()
        .args(["convert", "--to", "pddl", "-o"])
        .arg(&problem)
        .arg(repo("domains/kitchen/heat_croissant.yaml"))
        .assert()
        .success();
    let plan = planner().args(["plan", "--optimal"]).arg(&problem).assert().success();
    let out = String::from_utf8_lossy(&plan.get_output().stdout).into_owned();
    let steps: Vec<&str> = out.lines().filter(|l| l.starts_with('(')).collect();
    assert_eq!(steps.len(), 7, "{out}");
    assert_eq!(steps[0], "(press-on button stove4)");
    assert_eq!(steps[6], "(press-off button stove4)");
}

#[test]
fn an_undefined_predicate_is_an_input_error() {
    let dir = tempfile::tempdir().expect("tempdir");
    let file = dir.path().join("bad.pddl");
    std::fs::write(
        &file,
        "(define (domain d) (:requirements :strips)\n (:predicates (p))\n (:action a :parameters () :precondition (q) :effect (p)))\n",
    )
    .expect("writes");
    planner()
        .arg("convert")
        .arg(&file)
        .assert()
        .code(31)
        .stderr(predicate::str::contains("bad.pddl:3"))
        .stderr(predicate::str::contains("q"));
}

#[test]
fn an_unsupported_requirement_is_refused_by_name() {
    let dir = tempfile::tempdir().expect("tempdir");
    let file = dir.path().join("durative.pddl");
    std::fs::write(&file, "(define (domain d)\n  (:requirements :strips :durative-actions))\n")
        .expect("writes");
    planner()
        .arg("convert")
        .arg(&file)
        .assert()
        .code(34)
        .stderr(predicate::str::contains(":durative-actions"));
}

#[test]
fn contradicting_flags_are_a_config_error() {
    planner()
        .args(["convert", "--to", "pddl", "-o", "out.yaml"])
        .arg(repo("domains/kitchen/domain.pddl"))
        .assert()
        .code(36);
    planner()
        .args(["convert", "-o", "out.txt"])
        .arg(repo("domains/kitchen/domain.pddl"))
        .assert()
        .code(36);
}

#[test]
fn converting_a_file_onto_itself_exits_36_and_leaves_it_intact() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let path = dir.path().join("domain.pddl");
    std::fs::copy(repo("domains/kitchen/domain.pddl"), &path).expect("copies");
    let before = std::fs::read(&path).expect("reads");
    planner().args(["convert", "--to", "pddl"]).arg(&path).arg("-o").arg(&path).assert().code(36);
    assert_eq!(std::fs::read(&path).expect("reads"), before);
}
