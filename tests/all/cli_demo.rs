//! `planner demo`: records MCAP demonstrations; bad flags and bad scene files have their exit
//! codes (36 flags, 31 input).

use assert_cmd::Command;
use predicates::prelude::*;

fn planner() -> Command {
    Command::cargo_bin("planner").expect("the planner binary is built by cargo test")
}

fn kitchen() -> String {
    format!("{}/domains/kitchen/scene.yaml", env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn demo_writes_k_mcap_files_that_read_back() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let out = dir.path().join("press");
    planner()
        .args(["demo", "press", "--scene", &kitchen(), "-n", "2", "--seed", "7", "-o"])
        .arg(&out)
        .assert()
        .success()
        .stdout(
            predicate::str::contains("press-0.mcap").and(predicate::str::contains("press-1.mcap")),
        );
    for i in 0..2 {
        let demo = skills::Demonstration::read_mcap(out.join(format!("press-{i}.mcap")))
            .expect("a demonstration the skills crate reads");
        assert_eq!(demo.effect, "pressed");
        assert!(demo.samples.len() > 50);
        assert!(demo.samples[0].states.contains_key("stove"));
    }
    // The same seed writes the same bytes.
    let again = dir.path().join("again");
    planner()
        .args(["demo", "press", "--scene", &kitchen(), "-n", "1", "--seed", "7", "-o"])
        .arg(&again)
        .assert()
        .success();
    let a = std::fs::read(out.join("press-0.mcap")).expect("written");
    let b = std::fs::read(again.join("press-0.mcap")).expect("written");
    assert_eq!(a, b);
}

#[test]
fn an_unknown_skill_or_a_skill_the_scene_cannot_host_is_a_flag_error() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    planner()
        .args(["demo", "juggle", "--scene", &kitchen(), "-o"])
        .arg(dir.path())
        .assert()
        .code(36)
        .stderr(predicate::str::contains("juggle").and(predicate::str::contains("push-far")));
    planner()
        .args(["demo", "push-far", "--scene", &kitchen(), "-o"])
        .arg(dir.path())
        .assert()
        .code(36)
        .stderr(predicate::str::contains("no block"));
    planner().args(["demo", "press", "-o"]).arg(dir.path()).assert().code(36);
}

#[test]
fn a_bad_scene_file_is_an_input_error_with_its_line() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let scene = dir.path().join("scene.yaml");
    std::fs::write(
        &scene,
        "name: bad\ntable: { top: 0.0, min: [0.2, -0.5], max: [1.0, 0.5] }\nobjects:\n  - name: b\n    kind: block\n    colour: red\n",
    )
    .expect("written");
    planner()
        .args(["demo", "press", "--scene"])
        .arg(&scene)
        .arg("-o")
        .arg(dir.path())
        .assert()
        .code(31)
        .stderr(predicate::str::contains("scene.yaml:6:").and(predicate::str::contains("colour")));
}

/// Issue 14: `-n` has a documented range (1 to 1000); beyond it the flag is refused (exit 36).
#[test]
fn a_demonstration_count_out_of_range_exits_36() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    for count in ["0", "2000"] {
        planner()
            .args(["demo", "press", "--scene", &kitchen(), "-n", count, "-o"])
            .arg(dir.path())
            .assert()
            .code(36)
            .stderr(predicate::str::contains("count"));
    }
}

/// Issue 14: a scene whose start region is infinite is an input error (it panicked).
#[test]
fn a_scene_with_an_infinite_start_region_exits_31() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let scene = dir.path().join("scene.yaml");
    std::fs::write(
        &scene,
        "name: t\ntable: { top: 0.0, min: [0.2, -0.5], max: [1.0, 0.5] }\n\
         start_region: { min: [-.inf, -0.2, 0.2], max: [0.6, 0.2, 0.4] }\nobjects:\n  \
         - { name: b, kind: button, shape: { button: { radius: 0.03, height: 0.04, travel: 0.01 } }, at: [0.5, 0.0] }\n",
    )
    .expect("written");
    planner()
        .args(["demo", "press", "--scene"])
        .arg(&scene)
        .arg("-o")
        .arg(dir.path())
        .assert()
        .code(31)
        .stderr(predicate::str::contains("start_region.min"));
}
