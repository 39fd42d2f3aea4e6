//! `planner validate`: 0 for a valid plan, 1 for an invalid one (with the failing step and
//! literal, or the unmet goal), 31 for a malformed plan file.

use std::path::{Path, PathBuf};

use assert_cmd::Command;
use predicates::prelude::*;

fn planner() -> Command {
    Command::cargo_bin("planner").expect("the planner binary is built by cargo test")
}

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

fn plan_file(dir: &Path, text: &str) -> PathBuf {
    let path = dir.join("plan.txt");
    std::fs::write(&path, text).expect("writes");
    path
}

const PAPER_PLAN: &str = "; the paper's plan, in mixed case and with comments
(press-on button stove4)
(GRASP croissant dish)   ; upper case is fine
(release croissant pan stove4)
(heat croissant pan stove4)
(grasp croissant pan)
(release croissant dish stove1)
(press-off button stove4)
; cost = 7 (unit cost)
";

#[test]
fn the_papers_plan_is_valid() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let plan = plan_file(dir.path(), PAPER_PLAN);
    planner()
        .arg("validate")
        .arg(repo("domains/kitchen/heat_croissant.pddl"))
        .arg(&plan)
        .assert()
        .code(0)
        .stdout(predicate::str::contains("Plan valid: 7 steps, cost 7"));
}

#[test]
fn a_failing_precondition_names_step_line_and_literal() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    // Releasing into the pan before the stove is lit.
    let plan = plan_file(dir.path(), "(grasp croissant dish)\n\n(release croissant pan stove4)\n");
    planner()
        .arg("validate")
        .arg(repo("domains/kitchen/heat_croissant.pddl"))
        .arg(&plan)
        .assert()
        .code(1)
        .stdout(
            predicate::str::contains(format!("{}: step 2 (line 3)", plan.display()))
                .and(predicate::str::contains("(release croissant pan stove4)"))
                .and(predicate::str::contains("(lit stove4)")),
        );
}

#[test]
fn an_unmet_goal_names_the_goal_literal() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let plan = plan_file(dir.path(), "(press-on button stove4)\n");
    let out = planner()
        .args(["validate", "--json"])
        .arg(repo("domains/kitchen/heat_croissant.pddl"))
        .arg(&plan)
        .assert()
        .code(1)
        .get_output()
        .stdout
        .clone();
    let json: serde_json::Value = serde_json::from_slice(&out).expect("JSON");
    assert_eq!(json["valid"], false);
    assert_eq!(json["failure_detail"]["kind"], "goal");
    assert_eq!(json["failure_detail"]["literal"], "(hot croissant)");
}

#[test]
fn unknown_actions_wrong_arity_and_objects_are_invalid() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let problem = repo("domains/kitchen/heat_croissant.pddl");
    for (text, expected) in [
        ("(fly croissant)\n", "unknown action `fly`"),
        ("(grasp croissant)\n", "takes 2 argument(s), found 1"),
        ("(grasp bagel dish)\n", "unknown object `bagel`"),
        ("(grasp dish croissant)\n", "is not of type food"),
    ] {
        let plan = plan_file(dir.path(), text);
        planner()
            .arg("validate")
            .arg(&problem)
            .arg(&plan)
            .assert()
            .code(1)
            .stdout(predicate::str::contains(expected));
    }
}

#[test]
fn a_malformed_plan_file_exits_31() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let problem = repo("domains/kitchen/heat_croissant.pddl");
    for text in ["(grasp croissant dish\n", "grasp croissant dish\n", "()\n"] {
        let plan = plan_file(dir.path(), text);
        planner()
            .arg("validate")
            .arg(&problem)
            .arg(&plan)
            .assert()
            .code(31)
            .stderr(predicate::str::contains("plan.txt:1"));
    }
    planner().arg("validate").arg(&problem).arg(dir.path().join("none.txt")).assert().code(31);
}

#[test]
fn adl_and_cost_plans_validate() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    for problem in ["domains/briefcase/p03.pddl", "domains/transport/p03.pddl"] {
        let plan = dir.path().join("out.plan");
        planner().args(["plan", "-o"]).arg(&plan).arg(repo(problem)).assert().code(0);
        planner().arg("validate").arg(repo(problem)).arg(&plan).assert().code(0);
    }
}

#[test]
fn disjunctive_and_existential_goals_are_checked() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let problem = dir.path().join("p.pddl");
    std::fs::write(
        &problem,
        "(define (problem p) (:domain kitchen)
           (:objects croissant - food dish pan - container stove1 stove4 - stove button - button)
           (:init (in croissant dish) (hand-empty) (on-stove dish stove1) (on-stove pan stove4)
                  (controls button stove4) (cookware pan))
           (:goal (or (hot croissant)
                      (exists (?c - container) (and (in croissant ?c) (not (= ?c dish)))))))",
    )
    .expect("writes");
    let domain = repo("domains/kitchen/domain.pddl");
    let good = plan_file(
        dir.path(),
        "(press-on button stove4)\n(grasp croissant dish)\n(release croissant pan stove4)\n",
    );
    planner().args(["validate", "--domain"]).arg(&domain).arg(&problem).arg(&good).assert().code(0);
    let short = plan_file(dir.path(), "(press-on button stove4)\n(grasp croissant dish)\n");
    planner()
        .args(["validate", "--domain"])
        .arg(&domain)
        .arg(&problem)
        .arg(&short)
        .assert()
        .code(1)
        .stdout(predicate::str::contains("goal").and(predicate::str::contains("(or")));
}

#[test]
fn a_plan_file_that_is_not_utf8_is_named_with_its_byte() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let plan = dir.path().join("binary.plan");
    std::fs::write(&plan, b"(grasp croissant dish)\n\xff\xfe").expect("writes");
    let out = planner()
        .arg("validate")
        .arg(repo("domains/kitchen/heat_croissant.pddl"))
        .arg(&plan)
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(31));
    // One line (miette wraps the report): the file with the line and column, and the byte.
    let stderr = String::from_utf8_lossy(&out.stderr);
    let words: Vec<&str> = stderr.split_whitespace().filter(|w| *w != "│").collect();
    let stderr = words.join(" ");
    assert!(
        stderr.contains("binary.plan:2:1: not a text file (invalid UTF-8 at byte 23)"),
        "{stderr}"
    );
}
