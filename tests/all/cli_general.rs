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

#[test]
fn a_reader_closing_the_pipe_ends_the_command_quietly() {
    // `planner convert ... | head -0`: the read end is closed before the command prints.
    let mut child = std::process::Command::new(assert_cmd::cargo::cargo_bin("planner"))
        .args(["convert", "domains/logistics/p05.pddl", "--to", "yaml"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("planner starts");
    drop(child.stdout.take());
    let output = child.wait_with_output().expect("planner ends");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "exit {:?}, stderr:\n{stderr}", output.status.code());
    assert!(!stderr.contains("internal error"), "{stderr}");
}
