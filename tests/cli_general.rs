//! The `planner` command as a whole: help, version, usage errors and their exit codes.

use assert_cmd::Command;
use predicates::prelude::*;

fn planner() -> Command {
    Command::cargo_bin("planner").expect("the planner binary is built by cargo test")
}

#[test]
fn help_lists_every_subcommand() {
    let assert = planner().arg("--help").assert().success();
    let out = String::from_utf8_lossy(&assert.get_output().stdout).into_owned();
    for sub in ["plan", "validate", "convert", "learn", "skill", "demo", "run", "experiment"] {
        assert!(out.contains(sub), "`planner --help` does not mention `{sub}`:\n{out}");
    }
}

#[test]
fn version_prints_the_package_version() {
    planner()
        .arg("--version")
        .assert()
        .success()
        .stdout(predicate::str::contains(env!("CARGO_PKG_VERSION")));
}

#[test]
fn an_unknown_subcommand_is_a_usage_error() {
    planner().arg("fly").assert().code(2).stderr(predicate::str::contains("fly"));
}

#[test]
fn a_missing_argument_is_a_usage_error() {
    planner().arg("plan").assert().code(2);
}
