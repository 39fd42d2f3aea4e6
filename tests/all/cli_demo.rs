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

/// The press skill's teaching file.
fn press() -> String {
    format!("{}/domains/kitchen/demos/press/teach.yaml", env!("CARGO_MANIFEST_DIR"))
}

/// `planner demo press` from its teaching file, `count` demonstrations of seed 7 into `out`.
fn press_demos(count: usize, out: &std::path::Path) -> assert_cmd::assert::Assert {
    planner()
        .args(["demo", "press", "--teach", &press(), "--scene", &kitchen(), "--seed", "7"])
        .arg("-n")
        .arg(count.to_string())
        .arg("-o")
        .arg(out)
        .assert()
}

#[test]
fn demo_writes_k_mcap_files_that_read_back() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let out = dir.path().join("press");
    press_demos(2, &out).success().stdout(
        predicate::str::contains("press-0.mcap").and(predicate::str::contains("press-1.mcap")),
    );
    for i in 0..2 {
        let demo = skills::Demonstration::read_mcap(out.join(format!("press-{i}.mcap")))
            .expect("a demonstration the skills crate reads");
        // The teaching file gives each direction its own effect.
        assert_eq!(demo.effect, ["switched-on", "switched-off"][i]);
        assert!(demo.samples.len() > 50);
        assert!(demo.samples[0].states.contains_key("stove"));
    }
    // The same seed writes the same bytes.
    let again = dir.path().join("again");
    press_demos(1, &again).success();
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
        .stderr(
            predicate::str::contains("juggle")
                .and(predicate::str::contains("push-far"))
                .and(predicate::str::contains("--teach FILE")),
        );
    planner()
        .args(["demo", "push-far", "--scene", &kitchen(), "-o"])
        .arg(dir.path())
        .assert()
        .code(36)
        .stderr(predicate::str::contains("no block"));
    planner().args(["demo", "grasp", "-o"]).arg(dir.path()).assert().code(36);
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
        .args(["demo", "grasp", "--scene"])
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
            .args(["demo", "press", "--teach", &press(), "--scene", &kitchen(), "-n", count, "-o"])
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
        .args(["demo", "grasp", "--scene"])
        .arg(&scene)
        .arg("-o")
        .arg(dir.path())
        .assert()
        .code(31)
        .stderr(predicate::str::contains("start_region.min"));
}

/// A teaching file in a domain folder: `planner demo SKILL --domain DIR` performs
/// `DIR/demos/SKILL/teach.yaml` in `DIR/scene.yaml` and writes beside it.
fn domain_with_teaching(teach: &str) -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("a temporary folder");
    std::fs::copy(kitchen(), dir.path().join("scene.yaml")).expect("the scene copied");
    let skill = dir.path().join("demos/place");
    std::fs::create_dir_all(&skill).expect("the skill folder");
    std::fs::write(skill.join("teach.yaml"), teach).expect("written");
    dir
}

const PLACE: &str = "reference: stove2\neffect: placed\nsetup: [ { hold: croissant }, { start: random } ]\n\
moves:\n  - to: [0, 0, 0.12]\n  - to: [0, 0, 0.03]\n  - { dwell: 0.4, gripper: open }\n  - to: [0, 0, 0.12]\n\
expect: { rests_on: { object: croissant, on: stove2 } }\n";

#[test]
fn a_skill_with_a_teaching_file_is_demonstrated_without_rust() {
    let dir = domain_with_teaching(PLACE);
    planner()
        .args(["demo", "place", "-n", "2", "--domain"])
        .arg(dir.path())
        .assert()
        .success()
        .stdout(
            predicate::str::contains("place-1.mcap").and(predicate::str::contains("effect placed")),
        );
    let demo = skills::Demonstration::read_mcap(dir.path().join("demos/place/place-1.mcap"))
        .expect("a demonstration the skills crate reads");
    assert_eq!(demo.effect, "placed");
}

#[test]
fn a_teaching_file_that_is_wrong_exits_31_naming_it() {
    // Moves that do not achieve `expect`.
    let dir = domain_with_teaching(&PLACE.replace("on: stove2", "on: stove3"));
    planner()
        .args(["demo", "place", "--domain"])
        .arg(dir.path())
        .assert()
        .code(31)
        .stderr(predicate::str::contains("teach.yaml: the moves do not achieve `expect`"));
    // A name the scene does not have, at its line.
    let dir = domain_with_teaching(&PLACE.replace("hold: croissant", "hold: bagel"));
    planner()
        .args(["demo", "place", "--domain"])
        .arg(dir.path())
        .assert()
        .code(31)
        .stderr(predicate::str::contains("teach.yaml:3: hold refers to `bagel`"));
    // A skill with neither a teaching file nor a built-in script: the flags are wrong.
    planner()
        .args(["demo", "wave", "--domain"])
        .arg(dir.path())
        .assert()
        .code(36)
        .stderr(predicate::str::contains("demos/wave/teach.yaml"));
}
