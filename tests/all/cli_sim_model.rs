//! `planner sim model`: the MJCF of the scene a problem, a scene file or a domain folder names,
//! on stdout or written atomically to `-o`, and its exit codes (0, 31, 36).

use std::path::{Path, PathBuf};

use assert_cmd::Command;
use predicates::prelude::*;

fn planner() -> Command {
    Command::cargo_bin("planner").expect("the planner binary is built by cargo test")
}

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

/// `planner sim model ARGS` on stdout, succeeding.
fn model(args: &[&Path]) -> String {
    let out = planner().args(["sim", "model"]).args(args).assert().success();
    String::from_utf8(out.get_output().stdout.clone()).expect("MJCF is UTF-8")
}

#[test]
fn a_problem_its_scene_file_and_its_folder_give_the_same_model_of_the_scene() {
    let by_problem = model(&[&repo("domains/kitchen/heat_croissant.pddl")]);
    assert!(by_problem.starts_with("<mujoco model=\"kitchen\">"), "{by_problem}");
    for part in ["<body name=\"croissant\"", "<freejoint name=\"pan\"/>", "gripper/left_pad"] {
        assert!(by_problem.contains(part), "{part} missing");
    }
    assert_eq!(model(&[&repo("domains/kitchen/scene.yaml")]), by_problem);
    assert_eq!(model(&[&repo("domains/kitchen")]), by_problem);
    // A problem with a scene of its own (`<problem>.scene.yaml`) gets that one.
    let maze = model(&[&repo("domains/maze/maze2.pddl")]);
    assert!(maze.starts_with("<mujoco model=\"maze2\">"), "{maze}");
    let mirrored = model(&[&repo("domains/kitchen/mirrored.scene.yaml")]);
    assert_ne!(mirrored, by_problem, "a scene file is read as given");
}

#[test]
fn dash_o_writes_the_model_and_refuses_to_overwrite_the_scene_it_reads() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("kitchen.xml");
    planner()
        .args(["sim", "model", "-o"])
        .arg(&out)
        .arg(repo("domains/kitchen/heat_croissant.pddl"))
        .assert()
        .success()
        .stdout("");
    let written = std::fs::read_to_string(&out).expect("written");
    assert_eq!(written, model(&[&repo("domains/kitchen")]));

    let scene = dir.path().join("scene.yaml");
    let text = std::fs::read_to_string(repo("domains/kitchen/scene.yaml")).expect("scene");
    std::fs::write(&scene, &text).expect("copied");
    planner()
        .args(["sim", "model", "-o"])
        .arg(&scene)
        .arg(dir.path())
        .assert()
        .code(36)
        .stderr(predicate::str::contains("is an input file of this command"));
    assert_eq!(std::fs::read_to_string(&scene).expect("kept"), text, "the scene is untouched");
}

#[test]
fn a_missing_or_bad_scene_exits_31_naming_the_file() {
    let dir = tempfile::tempdir().expect("tempdir");
    let problem = dir.path().join("p.pddl");
    std::fs::write(&problem, "(define (problem p) (:domain d) (:init) (:goal (and)))\n")
        .expect("written");
    planner().args(["sim", "model"]).arg(&problem).assert().code(31).stderr(
        predicate::str::contains("p.scene.yaml").and(predicate::str::contains("scene.yaml")),
    );
    let scene = dir.path().join("scene.yaml");
    std::fs::write(
        &scene,
        "name: t\ntable: { top: 0.0, min: [0.2, -0.5], max: [1.0, 0.5] }\nobjects: 3\n",
    )
    .expect("written");
    planner()
        .args(["sim", "model"])
        .arg(&scene)
        .assert()
        .code(31)
        .stderr(predicate::str::contains("scene.yaml:3:"));
}
