//! One way to learn a skill: `planner learn --demos` builds the job a `skills.yaml` binding
//! builds (the same overrides, parsers and defaults), so the same demonstrations and overrides
//! give the same skill file, byte for byte.

#![allow(clippy::unwrap_used)] // tests unwrap what they set up

use assert_cmd::Command;

use crate::run_errors::kitchen_copy;

fn planner() -> Command {
    Command::cargo_bin("planner").unwrap()
}

/// The kitchen's press binding with every override skills.yaml has, set.
const OVERRIDES: &str = "    skill: press\n    fine_within: 0.12\n    fine: { positions: 9, side: 0.24 }\n    \
    waypoints: 12\n    coarse: { positions: 6, side: 0.6 }\n    structure: learned\n    score: aic\n    \
    move_distance_bins: 5\n    neighbours: 1\n    prior: 0.5\n    clamp_to_end: false\n    \
    demo_move_weight: 2\n";

#[test]
fn learn_demos_and_a_binding_make_byte_identical_skills() {
    let (dir, _) = kitchen_copy();
    let (from_binding, demos) = learn_press_from_binding(dir.path(), OVERRIDES);
    assert_eq!(demos.len(), 8, "press taught on both sides");
    let from_flags = dir.path().join("flags.skill.json");
    planner()
        .arg("learn")
        .arg("--demos")
        .args(&demos)
        .args(["--states", "stove", "--fine-within", "0.12", "--fine-positions", "9"])
        .args(["--fine-side", "0.24", "--waypoints", "12", "--coarse-positions", "6"])
        .args(["--coarse-side", "0.6", "--structure", "learned", "--score", "aic"])
        .args(["--move-distance-bins", "5", "--neighbours", "1", "--prior", "0.5", "--no-clamp"])
        .args(["--demo-move-weight", "2", "-o"])
        .arg(&from_flags)
        .assert()
        .success();
    let a = std::fs::read(from_binding.join("press.skill.json")).unwrap();
    let b = std::fs::read(&from_flags).unwrap();
    assert!(a == b, "the two doors learned different skills");

    // A different override is a different skill: the comparison can fail.
    let other = dir.path().join("other.skill.json");
    planner()
        .arg("learn")
        .arg("--demos")
        .args(&demos)
        .args(["--states", "stove", "--fine-within", "0.12", "--fine-positions", "9"])
        .args(["--fine-side", "0.24", "--waypoints", "11", "-o"])
        .arg(&other)
        .assert()
        .success();
    assert!(std::fs::read(&other).unwrap() != a);
}

/// Both doors parse a value with the same parser, so they refuse it in the same words.
#[test]
fn both_doors_refuse_a_value_in_the_same_words() {
    let (dir, _) = kitchen_copy();
    let bindings = dir.path().join("skills.yaml");
    let text = std::fs::read_to_string(&bindings).unwrap();
    let edited = text.replace(
        "    skill: press\n    fine_within: auto\n",
        "    skill: press\n    fine: { positions: 40 }\n",
    );
    std::fs::write(&bindings, edited).unwrap();
    planner()
        .args(["learn", "--domain"])
        .arg(dir.path())
        .assert()
        .code(31)
        .stderr(predicates::str::contains("positions or `auto`, got 40"));
    planner()
        .args(["learn", "--demos"])
        .arg(dir.path().join("demos/press/press-0.mcap"))
        .args(["--fine-positions", "40", "-o"])
        .arg(dir.path().join("x.skill.json"))
        .assert()
        .code(2)
        .stderr(predicates::str::contains("positions or `auto`, got 40"));
}

/// `fine: auto` is on both sides: `--fine-positions auto` chooses the fine resolution by
/// evaluation as the binding's `fine: auto` does, and the two choose the same.
#[test]
fn fine_auto_is_the_same_choice_from_both_doors() {
    let (dir, _) = kitchen_copy();
    let auto = "    skill: press\n    fine_within: 0.12\n    fine: auto\n";
    let (from_binding, demos) = learn_press_from_binding(dir.path(), auto);
    let from_flags = dir.path().join("flags.skill.json");
    planner()
        .arg("learn")
        .arg("--demos")
        .args(&demos)
        .args(["--states", "stove", "--fine-within", "0.12", "--fine-positions", "auto", "-o"])
        .arg(&from_flags)
        .assert()
        .success();
    let a = std::fs::read(from_binding.join("press.skill.json")).unwrap();
    let b = std::fs::read(&from_flags).unwrap();
    assert!(a == b, "the two doors chose differently");
    let json: serde_json::Value = serde_json::from_slice(&b).unwrap();
    assert!(
        json["fine_resolution"].is_object(),
        "the choice is recorded: {}",
        json["fine_resolution"]
    );
}

/// Gives the press bindings of the kitchen copy in `dir` the keys `press` (both press-on and
/// press-off), learns press-on's skill through the binding, and returns the folder it was
/// written to and the press demonstrations (MCAP, sorted) for the flags' side.
fn learn_press_from_binding(
    dir: &std::path::Path,
    press: &str,
) -> (std::path::PathBuf, Vec<std::path::PathBuf>) {
    let bindings = dir.join("skills.yaml");
    let text = std::fs::read_to_string(&bindings).unwrap();
    let edited = text.replace("    skill: press\n    fine_within: auto\n", press);
    assert_eq!(edited.matches(press).count(), 2, "press-on and press-off");
    std::fs::write(&bindings, edited).unwrap();
    let from_binding = dir.join("binding");
    planner()
        .args(["learn", "press-on", "--domain"])
        .arg(dir)
        .arg("-o")
        .arg(&from_binding)
        .assert()
        .success();
    let mut demos: Vec<_> = std::fs::read_dir(dir.join("demos/press"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "mcap"))
        .collect();
    demos.sort();
    (from_binding, demos)
}
