//! Tests that need something of the machine: a private network namespace (DDS discovery
//! multicasts, so every participant runs inside one the test makes) or a Python venv with a peer
//! from PyPI.
//!
//! Outside CI such a test may skip, saying why on stderr. Under `CI=true` a test that cannot run
//! fails instead: CI runs as root and can make both, so a skip there would pass a test that
//! checked nothing. Each outcome leaves a mark under `target/tmp/environment-tests/`
//! (`NAME.ran`, `NAME.skipped`), which `.ci/run` counts and prints after the tests.
//!
//! Shared by the workspace's test binaries through `#[path]`, so both follow one rule.

#![allow(dead_code)] // each test binary uses part of it

use std::path::PathBuf;
use std::process::Command;

/// Set inside the namespace, so that the re-run test does the work instead of re-running.
const INSIDE: &str = "PLANNER_ROS2_NETNS";
/// `lo` up with multicast and a route for DDS discovery's group, then the test binary.
const SETUP: &str = "ip link set lo up && ip link set lo multicast on && \
                     ip route add 224.0.0.0/4 dev lo && exec \"$0\" \"$@\"";

/// Whether this run is CI's, where every test must run.
pub fn under_ci() -> bool {
    std::env::var("CI").is_ok_and(|v| v == "true" || v == "1")
}

fn marks() -> PathBuf {
    PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("environment-tests")
}

fn mark(test: &str, outcome: &str) {
    let dir = marks();
    // A mark that cannot be written costs the count, not the test.
    let _ = std::fs::create_dir_all(&dir);
    let _ = std::fs::write(dir.join(format!("{}.{outcome}", test.replace("::", "-"))), "");
}

/// Test `test` has what it needs and runs.
pub fn ran(test: &str) {
    mark(test, "ran");
}

/// Test `test` cannot run here because of `why`: under CI a failure, elsewhere a skip said on
/// stderr. The caller returns right after.
pub fn cannot_run(test: &str, why: &str) {
    mark(test, "skipped");
    assert!(!under_ci(), "{test} cannot run, and CI=true needs every test to: {why}");
    eprintln!("{test} did not run (CI=true would fail it): {why}");
}

/// True inside a private network namespace (do the work there); outside, re-runs `test` (its
/// `module::name` path in this test binary) in a new one and asserts that it passed, then
/// returns false. Where no namespace can be made, [`cannot_run`] says why.
pub fn in_private_network(test: &str) -> bool {
    if std::env::var_os(INSIDE).is_some() {
        return true;
    }
    let probe = Command::new("unshare").args(["-n", "true"]).output();
    if !probe.as_ref().is_ok_and(|o| o.status.success()) {
        cannot_run(
            test,
            &format!("no private network namespace (unshare -n needs root): {probe:?}"),
        );
        return false;
    }
    ran(test);
    let status = Command::new("unshare")
        .args(["-n", "sh", "-c", SETUP])
        .arg(std::env::current_exe().expect("the test binary's path"))
        .args(["--exact", test, "--nocapture"])
        .env(INSIDE, "1")
        .status()
        .expect("unshare starts");
    assert!(status.success(), "the test inside the namespace failed: {status}");
    false
}

/// The Python of the venv `target/<venv>` with `package` (from PyPI) importable as `module`, made
/// on first use and once per test binary: tests run in parallel, and two pips installing into
/// one venv at once fail. `Err` says why it cannot be made.
pub fn venv_python(venv: &str, module: &str, package: &str) -> Result<PathBuf, String> {
    use std::collections::BTreeMap;
    use std::sync::Mutex;
    static MADE: Mutex<BTreeMap<String, Result<PathBuf, String>>> = Mutex::new(BTreeMap::new());
    let mut made = MADE.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
    made.entry(venv.to_string()).or_insert_with(|| make_venv(venv, module, package)).clone()
}

fn make_venv(venv: &str, module: &str, package: &str) -> Result<PathBuf, String> {
    let target = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"))
        .parent()
        .map(std::path::Path::to_path_buf)
        .ok_or("no target folder")?;
    let venv = target.join(venv);
    let python = venv.join("bin/python");
    let ok = |c: &mut Command| c.output().is_ok_and(|o| o.status.success());
    if !python.is_file() && !ok(Command::new("python3").args(["-m", "venv"]).arg(&venv)) {
        return Err("python3 -m venv failed".into());
    }
    if !ok(Command::new(&python).args(["-c", &format!("import {module}")]))
        && !ok(Command::new(&python).args(["-m", "pip", "install", "--quiet", package]))
    {
        return Err(format!("pip install {package} failed"));
    }
    Ok(python)
}

/// [`venv_python`] for `test`: `None` when it cannot be made ([`cannot_run`] says why).
pub fn python_for(test: &str, venv: &str, module: &str, package: &str) -> Option<PathBuf> {
    match venv_python(venv, module, package) {
        Ok(python) => {
            ran(test);
            Some(python)
        }
        Err(why) => {
            cannot_run(test, &format!("no {package} (needs python3 with venv and pip): {why}"));
            None
        }
    }
}
