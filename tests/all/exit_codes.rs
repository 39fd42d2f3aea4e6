//! One exit code per kind of failure, the same in every subcommand (`src/exit.rs`): each case
//! below runs the subcommand that can produce the code. The README's table lists them.

use std::path::{Path, PathBuf};

use assert_cmd::Command;
use predicates::prelude::*;

fn planner() -> Command {
    Command::cargo_bin("planner").expect("the planner binary is built by cargo test")
}

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).expect("a writable temporary folder");
    path
}

fn kitchen_domain() -> String {
    std::fs::read_to_string(repo("domains/kitchen/domain.pddl")).expect("the kitchen domain")
}

/// A kitchen problem whose goal no action can reach: no button controls stove 1.
const UNSOLVABLE: &str = "(define (problem stove1-on) (:domain kitchen)
  (:objects croissant - food dish pan - container stove1 stove2 stove3 stove4 - stove
            button - button)
  (:init (in croissant dish) (hand-empty) (on-stove dish stove1) (on-stove pan stove4)
         (controls button stove4) (cookware pan))
  (:goal (lit stove1)))";

#[test]
fn run_exits_11_when_the_task_is_unsolvable_as_plan_does() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let problem = write(dir.path(), "stove1_on.pddl", UNSOLVABLE);
    let domain = repo("domains/kitchen/domain.pddl");
    planner().arg("plan").arg(&problem).arg("--domain").arg(&domain).assert().code(11);
    planner()
        .arg("run")
        .arg(&problem)
        .arg("--domain")
        .arg(&domain)
        .assert()
        .code(11)
        .stderr(predicate::str::contains("unsolvable"));
}

#[test]
fn run_exits_34_for_an_unsupported_requirement_as_plan_does() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let domain = kitchen_domain().replacen("(:requirements", "(:requirements :durative-actions", 1);
    write(dir.path(), "domain.pddl", &domain);
    let problem = write(
        dir.path(),
        "heat_croissant.pddl",
        &std::fs::read_to_string(repo("domains/kitchen/heat_croissant.pddl")).expect("a problem"),
    );
    for command in ["plan", "run"] {
        planner()
            .arg(command)
            .arg(&problem)
            .assert()
            .code(34)
            .stderr(predicate::str::contains("durative-actions"));
    }
}

#[test]
fn run_exits_31_for_a_malformed_forced_plan_and_names_its_line() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let plan = write(dir.path(), "bad.plan", "(press-on button stove4)\n(grasp croissant dish\n");
    planner()
        .arg("run")
        .arg(repo("domains/kitchen/heat_croissant.pddl"))
        .arg("--force-plan")
        .arg(&plan)
        .assert()
        .code(31)
        .stderr(predicate::str::contains("bad.plan"))
        .stderr(predicate::str::contains(":2:"));
}

#[test]
fn run_exits_1_when_the_run_ends_without_the_goal_and_max_time_holds_inside_actions() {
    // The first action (press-on) takes about 3.5 s: the run must stop within it, at 1 s.
    let assert = planner()
        .arg("run")
        .arg(repo("domains/kitchen/heat_croissant.pddl"))
        .args(["--max-time", "1", "--json"])
        .assert()
        .code(1);
    let report: serde_json::Value =
        serde_json::from_slice(&assert.get_output().stdout).expect("a JSON report");
    let time = report["sim_time"].as_f64().expect("sim_time");
    assert!(time <= 1.0 + 0.021, "the run went on to {time} s");
    assert!(report["end_reason"].as_str().is_some_and(|r| r.contains("time limit")), "{report}");
}

#[test]
fn run_and_experiment_exit_36_for_flags_that_do_not_fit() {
    planner()
        .arg("run")
        .arg(repo("domains/kitchen/heat_croissant.pddl"))
        .arg("--max-time=-1")
        .assert()
        .code(36);
    planner().args(["experiment", "boil-an-egg", "--runs", "1"]).assert().code(36);
    planner().args(["experiment", "heat-croissant", "--runs", "0"]).assert().code(36);
}

#[test]
fn run_and_experiment_exit_2_for_a_malformed_command_line() {
    planner().args(["run", "--no-such-flag"]).assert().code(2);
    planner().arg("experiment").assert().code(2);
}

#[test]
fn experiment_exits_31_for_a_broken_domain_folder() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let kitchen = dir.path().join("kitchen");
    std::fs::create_dir_all(&kitchen).expect("a folder");
    write(&kitchen, "domain.pddl", "(define (domain kitchen) (:predicates (p))");
    write(&kitchen, "heat_croissant.pddl", UNSOLVABLE);
    planner()
        .args(["experiment", "heat-croissant", "--runs", "1", "--domains"])
        .arg(dir.path())
        .assert()
        .code(31)
        .stderr(predicate::str::contains("domain.pddl"));
}

#[test]
fn run_exits_1_when_a_replan_proves_the_goal_unreachable() {
    // The pan is carried off the table: the croissant can never be heated.
    let dir = tempfile::tempdir().expect("a temporary folder");
    let schedule = write(
        dir.path(),
        "pan_away.yaml",
        "perturbations:\n  - when: { at: 1.0 }\n    do: { move: { object: pan, at: [-5, 3] } }\n",
    );
    planner()
        .arg("run")
        .arg(repo("domains/kitchen/heat_croissant.pddl"))
        .arg("--perturb")
        .arg(&schedule)
        .assert()
        .code(1)
        .stdout(predicate::str::contains("goal reached").not())
        .stdout(predicate::str::contains("unsolvable"));
}

#[test]
fn a_failed_run_leaves_an_existing_recording_untouched() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let record = write(dir.path(), "run.mcap", "an earlier recording");
    let schedule = write(dir.path(), "bad.yaml", "perturbations:\n  - when: { at: nope }\n");
    planner()
        .arg("run")
        .arg(repo("domains/kitchen/heat_croissant.pddl"))
        .arg("--perturb")
        .arg(&schedule)
        .arg("--record")
        .arg(&record)
        .assert()
        .code(31);
    assert_eq!(std::fs::read_to_string(&record).expect("still there"), "an earlier recording");
    let left: Vec<_> = std::fs::read_dir(dir.path()).expect("the folder").collect();
    assert_eq!(left.len(), 2, "no temporary file is left behind: {left:?}");
}

#[test]
fn run_refuses_to_record_over_its_own_input() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let problem = write(dir.path(), "stove1_on.pddl", UNSOLVABLE);
    let domain = repo("domains/kitchen/domain.pddl");
    planner()
        .arg("run")
        .arg(&problem)
        .arg("--domain")
        .arg(&domain)
        .arg("--record")
        .arg(&problem)
        .assert()
        .code(36)
        .stderr(predicate::str::contains("is an input"));
    assert_eq!(std::fs::read_to_string(&problem).expect("still there"), UNSOLVABLE);
}

/// A kitchen copy whose runs never end by themselves: the arm is held for good (the returned
/// perturbation schedule) and the skills never give up.
fn endless_kitchen() -> (tempfile::TempDir, PathBuf, PathBuf) {
    let (dir, problem) = crate::run_errors::kitchen_copy();
    let bindings = dir.path().join("skills.yaml");
    let text = std::fs::read_to_string(&bindings).expect("skills.yaml");
    let text =
        text.replace("  timeout: 30", "  timeout: 1e9").replace("  patience: 4", "  patience: 1e9");
    std::fs::write(&bindings, text).expect("skills.yaml written");
    let schedule = write(
        dir.path(),
        "hold.yaml",
        "perturbations:\n  - when: { at: 0.5 }\n    do: { hold_end_effector: 1e8 }\n",
    );
    // The skills learned into the copy's cache first: a signal during learning would end the
    // command before its runs start (with nothing recorded), and these tests stop runs.
    planner().arg("learn").arg("--domain").arg(dir.path()).assert().success();
    (dir, problem, schedule)
}

/// Sends SIGINT to `child` once it has had long enough to install its handler and start.
fn interrupt(child: &std::process::Child) {
    std::thread::sleep(std::time::Duration::from_secs(2));
    let killed = std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .expect("kill runs");
    assert!(killed.success());
}

#[test]
fn sigint_stops_a_run_with_exit_130_and_a_complete_recording() {
    let (dir, problem, schedule) = endless_kitchen();
    let record = dir.path().join("run.mcap");
    let mut child = std::process::Command::new(assert_cmd::cargo::cargo_bin("planner"))
        .arg("run")
        .arg(&problem)
        .args(["--max-time", "1e7", "--perturb"])
        .arg(&schedule)
        .arg("--record")
        .arg(&record)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("planner starts");
    // The signal once the run is under way (its recording begun: loading took its time), since
    // a run stopped before its first cycle keeps no recording.
    let started = std::time::Instant::now();
    let recording = || {
        std::fs::read_dir(dir.path())
            .expect("the folder")
            .any(|e| e.is_ok_and(|e| e.file_name().to_string_lossy().ends_with(".partial")))
    };
    while !recording() && started.elapsed() < std::time::Duration::from_secs(60) {
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    interrupt(&child);
    let status = child.wait().expect("planner ends");
    assert_eq!(status.code(), Some(130));
    let bytes = std::fs::read(&record).expect("the recording is in place");
    // A complete MCAP ends with its footer and the magic bytes, which readers need.
    assert!(bytes.ends_with(b"\x89MCAP0\r\n"), "no footer: {} bytes", bytes.len());
}

#[test]
fn a_missing_demos_folder_names_skills_yaml_its_line_and_the_action() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    for name in
        ["domain.pddl", "heat_croissant.pddl", "skills.yaml", "perception.yaml", "scene.yaml"]
    {
        std::fs::copy(repo("domains/kitchen").join(name), dir.path().join(name)).expect("a copy");
    }
    let skills = std::fs::read_to_string(dir.path().join("skills.yaml")).expect("skills.yaml");
    // Skills load in the order of their action names: `fetch` is the first.
    let line = 1 + skills.lines().position(|l| l == "  fetch:").expect("the fetch entry");
    planner()
        .arg("run")
        .arg(dir.path().join("heat_croissant.pddl"))
        .assert()
        .code(31)
        .stderr(predicate::str::contains(format!("skills.yaml:{line}:")))
        .stderr(predicate::str::contains("action `fetch`"))
        .stderr(predicate::str::contains("demos/fetch"));
}

#[test]
fn perception_errors_name_their_line_and_bad_bytes_their_line_and_column() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    for name in
        ["domain.pddl", "heat_croissant.pddl", "skills.yaml", "perception.yaml", "scene.yaml"]
    {
        std::fs::copy(repo("domains/kitchen").join(name), dir.path().join(name)).expect("a copy");
    }
    let perception = dir.path().join("perception.yaml");
    let text = std::fs::read_to_string(&perception).expect("perception.yaml");
    let line = 1 + text.lines().position(|l| l.starts_with("  on-stove:")).expect("on-stove");
    std::fs::write(&perception, text.replace("tolerance: 0.02", "tolerance: -0.02"))
        .expect("written");
    let problem = dir.path().join("heat_croissant.pddl");
    planner()
        .arg("run")
        .arg(&problem)
        .assert()
        .code(31)
        .stderr(predicate::str::contains(format!("perception.yaml:{line}:")))
        .stderr(predicate::str::contains("on-stove"));
    std::fs::write(&perception, text).expect("written");
    let mut bytes = b"defaults:\n  timeout: 30\n  pat".to_vec();
    bytes.extend([0xff, 0xfe]);
    std::fs::write(dir.path().join("skills.yaml"), bytes).expect("written");
    planner()
        .arg("run")
        .arg(&problem)
        .assert()
        .code(31)
        .stderr(predicate::str::contains("skills.yaml:3:6"))
        .stderr(predicate::str::contains("UTF-8"));
}

#[test]
fn sigint_stops_an_experiment_with_exit_130_and_the_table_of_the_runs_made() {
    // Runs that never end by themselves, many more than the cores.
    let (dir, _, schedule) = endless_kitchen();
    // `planner experiment` reads `<domains>/kitchen/`.
    let domains = tempfile::tempdir().expect("a temporary folder");
    std::os::unix::fs::symlink(dir.path(), domains.path().join("kitchen")).expect("a symlink");
    let mut child = std::process::Command::new(assert_cmd::cargo::cargo_bin("planner"))
        .args(["experiment", "heat-croissant", "--runs", "1000", "-vv", "--perturb"])
        .arg(&schedule)
        .arg("--domains")
        .arg(domains.path())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("planner starts");
    // The signal once a run has started (its debug line): loading can be stopped too, and a
    // loaded machine can take longer than any fixed wait to load the kitchen's skills.
    let stderr = child.stderr.take().expect("piped stderr");
    let mut lines = std::io::BufRead::lines(std::io::BufReader::new(stderr));
    assert!(
        lines.by_ref().map_while(Result::ok).any(|l| l.contains("run started")),
        "the experiment ended before any run started"
    );
    // The rest of stderr is drained, so the runs' debug lines never block on a full pipe.
    let drain = std::thread::spawn(move || lines.for_each(drop));
    interrupt(&child);
    let output = child.wait_with_output().expect("planner ends");
    drain.join().expect("stderr drained");
    assert_eq!(output.status.code(), Some(130));
    let table = String::from_utf8_lossy(&output.stdout);
    assert!(table.contains("heat-croissant: "), "no table: {table}");
    assert!(!table.contains("1000 runs"), "the runs not started are left out: {table}");
}
