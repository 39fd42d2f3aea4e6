//! The domain folder's conventions, one owner for every subcommand: a file the folder lacks is
//! the same error (exit 31) from `planner run`, `planner learn --domain`, `planner demo
//! --domain` and `planner sim serve DIR`, naming what was looked for and where.

#![allow(clippy::unwrap_used)] // tests unwrap what they set up

use assert_cmd::Command;
use executor::{DomainFolder, Error, Executor, domain_folder::MissingFile};

use crate::run_errors::kitchen_copy;

fn planner() -> Command {
    Command::cargo_bin("planner").unwrap()
}

#[test]
fn a_run_without_its_scene_names_both_scenes_it_looked_for() {
    let (dir, problem) = kitchen_copy();
    std::fs::remove_file(dir.path().join("scene.yaml")).unwrap();
    let own = dir.path().join("heat_croissant.scene.yaml");
    let shared = dir.path().join("scene.yaml");
    let err = Executor::load(&problem, None).unwrap_err();
    let Error::Missing(MissingFile { what, looked_for }) = &err else {
        panic!("expected a missing file, got {err:?}");
    };
    assert_eq!(what, "scene");
    assert_eq!(looked_for, &[own.clone(), shared.clone()]);
    let message = format!("no scene: looked for {} or {}", own.display(), shared.display());
    assert_eq!(err.to_string(), message);
    // The CLI prints the same error (wrapped to the terminal's width) and exits 31.
    planner()
        .args(["run", problem.to_str().unwrap()])
        .assert()
        .code(31)
        .stderr(predicates::str::contains("no scene: looked for"))
        .stderr(predicates::str::contains("heat_croissant.scene.yaml or"));
}

#[test]
fn a_problem_with_its_own_scene_uses_it() {
    let (dir, problem) = kitchen_copy();
    let own = dir.path().join("heat_croissant.scene.yaml");
    std::fs::rename(dir.path().join("scene.yaml"), &own).unwrap();
    let folder = DomainFolder::of_problem(&problem, None);
    assert_eq!(folder.scene().unwrap(), own);
    let executor = Executor::load(&problem, None).unwrap();
    assert_eq!(executor.files().scene, own);
}

#[test]
fn every_missing_file_of_a_run_is_named() {
    for (file, what) in [
        ("skills.yaml", "skill bindings (skills.yaml)"),
        ("perception.yaml", "perception rules (perception.yaml)"),
    ] {
        let (dir, problem) = kitchen_copy();
        let path = dir.path().join(file);
        std::fs::remove_file(&path).unwrap();
        let err = Executor::load(&problem, None).unwrap_err();
        assert_eq!(err.to_string(), format!("no {what}: looked for {}", path.display()));
        planner()
            .args(["run", problem.to_str().unwrap()])
            .assert()
            .code(31)
            .stderr(predicates::str::contains(format!("no {what}: looked for")));
    }
}

#[test]
fn learning_a_folder_without_a_domain_lists_the_candidates() {
    let dir = tempfile::tempdir().unwrap();
    let names: Vec<String> = ["domain.pddl", "domain.yaml", "domain.yml"]
        .iter()
        .map(|n| dir.path().join(n).display().to_string())
        .collect();
    let message = format!("no domain file: looked for {}, {} or {}", names[0], names[1], names[2]);
    let err = DomainFolder::at(dir.path()).domain().unwrap_err();
    assert_eq!(err.to_string(), message);
    let err = executor::learn::domain_skill_jobs(
        &DomainFolder::at(dir.path()),
        None,
        &Default::default(),
    )
    .unwrap_err();
    assert_eq!(err.to_string(), message);
    planner()
        .args(["learn", "--domain", dir.path().to_str().unwrap()])
        .assert()
        .code(31)
        .stderr(predicates::str::contains("no domain file: looked for"));
}

#[test]
fn learning_a_folder_finds_a_yaml_domain() {
    let (dir, _) = kitchen_copy();
    // The kitchen ships its domain in both formats; PDDL is the first candidate.
    let pddl = dir.path().join("domain.pddl");
    let yaml = dir.path().join("domain.yaml");
    assert_eq!(DomainFolder::at(dir.path()).domain().unwrap(), pddl);
    std::fs::remove_file(&pddl).unwrap();
    assert_eq!(DomainFolder::at(dir.path()).domain().unwrap(), yaml);
    planner()
        .args(["learn", "press-on", "--domain", dir.path().to_str().unwrap()])
        .assert()
        .success()
        .stdout(predicates::str::contains("learned `press`"));
}

#[test]
fn a_demo_folder_without_a_scene_names_it() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("scene.yaml");
    planner()
        .args(["demo", "grasp", "-n", "1", "--domain", dir.path().to_str().unwrap()])
        .assert()
        .code(31)
        .stderr(predicates::str::contains("no scene: looked for"))
        .stderr(predicates::str::contains(scene.file_name().unwrap().to_str().unwrap()));
    assert!(!dir.path().join("demos").exists(), "nothing recorded");
}

#[cfg(feature = "ros2")]
#[test]
fn serving_a_folder_without_a_scene_names_it() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("scene.yaml");
    planner()
        .args(["sim", "serve", dir.path().to_str().unwrap()])
        .assert()
        .code(31)
        .stderr(predicates::str::contains("no scene: looked for"))
        .stderr(predicates::str::contains(scene.file_name().unwrap().to_str().unwrap()));
}

#[test]
fn the_cache_and_demos_are_where_the_folder_says() {
    let (dir, _) = kitchen_copy();
    let folder = DomainFolder::at(dir.path());
    assert_eq!(folder.skill_cache("grasp"), dir.path().join(".cache/grasp.skill.json"));
    assert_eq!(folder.skill_demos("press"), dir.path().join("demos/press"));
    assert_eq!(folder.teach_file("press"), Some(dir.path().join("demos/press/teach.yaml")));
    assert_eq!(folder.teach_file("grasp"), None, "grasp's script is built in");
    assert_eq!(folder.robot(), Some(dir.path().join("robot.yaml")));
    std::fs::remove_file(dir.path().join("robot.yaml")).unwrap();
    assert_eq!(folder.robot(), None, "without it a ROS 2 robot takes the defaults");
    // `planner learn --domain` writes the cache `planner run` reads.
    planner()
        .args(["learn", "press-on", "--domain", dir.path().to_str().unwrap()])
        .assert()
        .success()
        .stdout(predicates::str::contains(folder.skill_cache("press").display().to_string()));
    assert!(folder.skill_cache("press").is_file());
}
