//! Deeply nested YAML (`[[[[…]]]]`, 100,000 levels in 200 KB) is refused before the parser sees
//! it, in every YAML file a command reads: the parser would spend time quadratic in the depth
//! (more than half a minute here) before saying anything.

use assert_cmd::Command;
use predicates::prelude::*;

use crate::run_errors::kitchen_copy;

fn deep() -> String {
    const LEVELS: usize = 100_000;
    format!("objects: {}{}\n", "[".repeat(LEVELS), "]".repeat(LEVELS))
}

fn planner() -> Command {
    Command::cargo_bin("planner").expect("the planner binary is built by cargo test")
}

/// The file, line and column of the first bracket past the bound (single words of the message:
/// the report is wrapped at 80 columns).
fn refused(file: &str) -> impl Predicate<str> {
    predicate::str::contains(format!("{file}:1:138")).and(predicate::str::contains("deeper"))
}

#[test]
fn every_yaml_loader_refuses_deep_flow_nesting_with_its_place() {
    let (dir, _) = kitchen_copy();
    let kitchen = dir.path();
    let problem = kitchen.join("heat_croissant.yaml");

    // The planner's YAML domain (through `plan` and through `run`).
    std::fs::write(kitchen.join("domain.yaml"), deep()).expect("write");
    planner().arg("plan").arg(&problem).assert().code(31).stderr(refused("domain.yaml"));
    std::fs::copy("domains/kitchen/domain.yaml", kitchen.join("domain.yaml")).expect("copy");

    // The executor's files, then the simulator's scene and a perturbation schedule.
    for file in ["skills.yaml", "perception.yaml", "scene.yaml"] {
        let original = std::fs::read(kitchen.join(file)).expect("read");
        std::fs::write(kitchen.join(file), deep()).expect("write");
        planner().arg("run").arg(&problem).assert().code(31).stderr(refused(file));
        std::fs::write(kitchen.join(file), original).expect("restore");
    }
    let schedule = kitchen.join("perturb.yaml");
    std::fs::write(&schedule, deep()).expect("write");
    planner()
        .arg("run")
        .arg(&problem)
        .arg("--perturb")
        .arg(&schedule)
        .assert()
        .code(31)
        .stderr(refused("perturb.yaml"));
}
