//! Inputs refused before anything moves: a missing binding, a mismatched scene, and the CLI's
//! exit codes for them.

#![allow(clippy::unwrap_used)] // test helpers unwrap like the tests they serve

use std::path::{Path, PathBuf};

use assert_cmd::Command;
use executor::{Error, Executor};

/// A copy of the kitchen domain folder (its files and demos) to break.
pub(crate) fn kitchen_copy() -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let src = Path::new("domains/kitchen");
    for entry in std::fs::read_dir(src).unwrap() {
        let path = entry.unwrap().path();
        if path.is_file() {
            std::fs::copy(&path, dir.path().join(path.file_name().unwrap())).unwrap();
        }
    }
    // Every skill's demos folder (its recordings and teaching file).
    for skill in std::fs::read_dir(src.join("demos")).unwrap() {
        let from = skill.unwrap().path();
        if !from.is_dir() {
            continue;
        }
        let to = dir.path().join("demos").join(from.file_name().unwrap());
        std::fs::create_dir_all(&to).unwrap();
        for entry in std::fs::read_dir(&from).unwrap() {
            let path = entry.unwrap().path();
            std::fs::copy(&path, to.join(path.file_name().unwrap())).unwrap();
        }
    }
    let problem = dir.path().join("heat_croissant.pddl");
    (dir, problem)
}

#[test]
fn a_missing_binding_names_the_action_and_the_file() {
    let (dir, problem) = kitchen_copy();
    let bindings = dir.path().join("skills.yaml");
    let text = std::fs::read_to_string(&bindings).unwrap();
    let cut = text.find("  heat:").unwrap();
    std::fs::write(&bindings, &text[..cut]).unwrap();
    let err = Executor::load(&problem, None).unwrap_err();
    assert!(matches!(&err, Error::MissingBinding { action, .. } if action == "heat"), "{err:?}");
    let message = err.to_string();
    assert!(message.contains("skills.yaml") && message.contains("`heat`"), "{message}");
    Command::cargo_bin("planner")
        .unwrap()
        .args(["run", problem.to_str().unwrap()])
        .assert()
        .code(31)
        .stderr(predicates::str::contains("heat"));
}

#[test]
fn a_scene_that_contradicts_the_init_lists_the_facts() {
    let (dir, problem) = kitchen_copy();
    let scene = dir.path().join("scene.yaml");
    let text = std::fs::read_to_string(&scene).unwrap();
    // The croissant starts in the pan instead of the dish.
    let text = text.replacen("    on: dish\n", "    on: pan\n", 1);
    std::fs::write(&scene, text).unwrap();
    let err = Executor::load(&problem, None).unwrap_err();
    let message = err.to_string();
    assert!(matches!(err, Error::SceneMismatch { .. }), "{message}");
    assert!(message.contains("(in croissant dish)"), "{message}");
    assert!(message.contains("(in croissant pan)"), "{message}");
}

#[test]
fn a_binding_whose_effect_the_skill_was_never_shown_is_refused() {
    let (dir, problem) = kitchen_copy();
    let bindings = dir.path().join("skills.yaml");
    let text = std::fs::read_to_string(&bindings).unwrap();
    // Ask the release skill for an effect no demonstration shows.
    let text = text.replace("effect: \"into-{?c}\"", "effect: \"onto-{?c}\"");
    std::fs::write(&bindings, text).unwrap();
    let err = Executor::load(&problem, None).unwrap_err();
    assert!(matches!(err, Error::BindingMismatch { .. }), "{err}");
    assert!(err.to_string().contains("effect `onto-"), "{err}");
}

#[test]
fn planner_run_prints_the_run_and_exits_zero_on_the_goal() {
    let out = Command::cargo_bin("planner")
        .unwrap()
        .args(["run", "domains/kitchen/heat_croissant.pddl", "--json", "--seed", "4"])
        .assert()
        .code(0)
        .get_output()
        .stdout
        .clone();
    let json: serde_json::Value = serde_json::from_slice(&out).unwrap();
    assert_eq!(json["goal_reached"], true);
    assert!(json["actions"].as_array().is_some_and(|a| a.len() >= 7));
    for key in ["replans", "perturbations", "final_facts"] {
        assert!(json.get(key).is_some(), "{key} missing from {json}");
    }
}

#[test]
fn a_stale_yaml_domain_beside_an_edited_pddl_one_is_reported() {
    let (dir, _) = kitchen_copy();
    let problem = dir.path().join("heat_croissant.yaml");
    let run = || Command::cargo_bin("planner").unwrap().arg("run").arg(&problem).assert().success();
    // A fresh copy: the twins say the same, whatever their times.
    let quiet = run();
    let stderr = String::from_utf8_lossy(&quiet.get_output().stderr).to_string();
    assert!(!stderr.contains("stale"), "{stderr}");
    // domain.pddl edited afterwards (one more predicate): the YAML one that is read is stale.
    std::thread::sleep(std::time::Duration::from_millis(20));
    let pddl = dir.path().join("domain.pddl");
    let text = std::fs::read_to_string(&pddl).unwrap();
    std::fs::write(&pddl, text.replacen("(hand-empty)", "(hand-empty)\n    (spare)", 1)).unwrap();
    let warned = run();
    let stderr = String::from_utf8_lossy(&warned.get_output().stderr).to_string();
    assert!(
        stderr.contains("domain.yaml is older than") && stderr.contains("domain.pddl"),
        "{stderr}"
    );
    // planner plan says the same.
    let planned =
        Command::cargo_bin("planner").unwrap().arg("plan").arg(&problem).assert().success();
    let stderr = String::from_utf8_lossy(&planned.get_output().stderr).to_string();
    assert!(stderr.contains("domain.yaml is older than"), "{stderr}");
}

/// Issue 12: a predicate written as an expression rule in perception.yaml, no Rust: the kitchen's
/// `on-stove` as a test reaches the goal as the built-in `on` rule does, and a typo in a test is
/// an input error at its line and column before anything moves.
#[test]
fn an_expression_rule_perceives_a_predicate_and_its_typos_are_located() {
    let (dir, problem) = kitchen_copy();
    let perception = dir.path().join("perception.yaml");
    let text = std::fs::read_to_string(&perception).unwrap();
    let builtin = "  on-stove: { rule: on, tolerance: 0.02 }\n";
    assert!(text.contains(builtin), "the kitchen's on-stove rule");
    let rule = "  on-stove:\n    rule: expression\n    args: [c, s]\n    \
                test: \"horizontal(c, s) <= radius(s) and abs(z(c) - top(s)) <= 0.02\"\n";
    std::fs::write(&perception, text.replace(builtin, rule)).unwrap();
    Command::cargo_bin("planner")
        .unwrap()
        .arg("run")
        .arg(&problem)
        .assert()
        .success()
        .stdout(predicates::str::contains("goal reached"));
    let typo = text.replace(builtin, &rule.replace("radius(s)", "radius(s"));
    std::fs::write(&perception, typo).unwrap();
    let line = text.lines().position(|l| l.starts_with("  on-stove")).unwrap() + 1;
    let out = Command::cargo_bin("planner").unwrap().arg("run").arg(&problem).output().unwrap();
    let stderr = stderr_of(&out);
    assert_eq!(out.status.code(), Some(31), "{stderr}");
    assert!(
        stderr
            .contains(&format!("perception.yaml:{line}:3: predicate `on-stove`: test, column 30:")),
        "{stderr}"
    );
    assert!(stderr.contains("`radius` takes 1 argument(s): expected `)`, found `and`"), "{stderr}");
}

/// A skill's learning settings in skills.yaml are checked when the file is read, by the skills
/// library's own bounds (those `planner learn --demos` meets): an impossible value names the
/// action and what is allowed.
#[test]
fn impossible_learning_settings_in_a_binding_are_refused() {
    for (setting, expected) in [
        ("fine_within: -1", "`fine_within` must be a distance > 0"),
        ("fine_within: far", "`fine_within` must be a distance > 0 or `auto`, got `far`"),
        ("fine: { positions: 40, side: 0.3 }", "`fine` needs 3 to 25 positions or `auto`, got 40"),
        ("fine: { positions: many }", "`fine` needs 3 to 25 positions or `auto`, got `many`"),
        ("fine: { positions: 9, side: 0 }", "`fine` needs a side > 0 m, got 0"),
        ("fine: finest", "`fine` must be `auto` or { positions, side }, got `finest`"),
        ("waypoints: 1", "waypoints = 1, expected ≥ 2"),
        ("waypoints: 5000", "`waypoints` = 5000, expected 2..=1000"),
        ("coarse: { positions: 100 }", "coarse vicinity: P = 100, expected 2..=64"),
        ("coarse: { side: -1 }", "coarse vicinity: Q = -1, expected a length > 0"),
        ("prior: 0", "prior = 0, expected a finite number > 0"),
        ("neighbours: 99", "`neighbours` = 99"),
        ("demo_move_weight: 1000", "`demo_move_weight` = 1000"),
        ("move_distance_bins: 0", "move_distance_bins"),
        ("structure: random", "unknown variant `random`, expected `fixed` or `learned`"),
        ("score: mdl", "unknown variant `mdl`, expected `bic` or `aic`"),
    ] {
        let (dir, problem) = kitchen_copy();
        let bindings = dir.path().join("skills.yaml");
        // The shipped bindings choose fine_within themselves (`auto`); each setting replaces it.
        let text =
            std::fs::read_to_string(&bindings).unwrap().replace("    fine_within: auto\n", "");
        let text = text.replace(
            "    start: { lift: 0.10 }\n",
            &format!("    start: {{ lift: 0.10 }}\n    {setting}\n"),
        );
        std::fs::write(&bindings, text).unwrap();
        let err = Executor::load(&problem, None).unwrap_err().to_string();
        assert!(err.contains(expected) && err.contains("release"), "{setting}: {err}");
    }
}

fn planner() -> Command {
    Command::cargo_bin("planner").unwrap()
}

fn stderr_of(output: &std::process::Output) -> String {
    // miette wraps at 80 columns: one line, for matching.
    let text = String::from_utf8_lossy(&output.stderr);
    let words = text.split_whitespace().filter(|w| !["│", "×", "╰─▶", "├─▶"].contains(w));
    words.collect::<Vec<_>>().join(" ")
}

/// A state read from a fact of a predicate the domain lacks (a typo) is refused at its line and
/// column in skills.yaml (exit 31): it would never be observed, and the action would time out.
#[test]
fn a_state_fact_of_an_unknown_predicate_is_refused_at_its_place() {
    let (dir, problem) = kitchen_copy();
    let bindings = dir.path().join("skills.yaml");
    let text = std::fs::read_to_string(&bindings).unwrap();
    let (before, _) = text.split_once("    states:").expect("a binding with states");
    let line = before.lines().count() + 2;
    let text =
        text.replacen("    states:\n", "    states:\n      contact: \"(hand-besid ?c)\"\n", 1);
    std::fs::write(&bindings, text).unwrap();
    let out = planner().args(["run", problem.to_str().unwrap()]).output().unwrap();
    let stderr = stderr_of(&out);
    assert_eq!(out.status.code(), Some(31), "{stderr}");
    assert!(stderr.contains(&format!("skills.yaml:{line}:16:")), "{stderr}");
    assert!(stderr.contains("`(hand-besid ?c)` names no predicate of the domain"), "{stderr}");
}

/// The scene's `controls:` is checked against the problem's static `(controls button stove4)`:
/// a button that switches stove 3 is refused before anything moves, naming both sides.
#[test]
fn a_scene_whose_button_controls_another_stove_is_refused_naming_both() {
    let (dir, problem) = kitchen_copy();
    let scene = dir.path().join("scene.yaml");
    let text = std::fs::read_to_string(&scene).unwrap();
    std::fs::write(&scene, text.replace("controls: [stove4]", "controls: [stove3]")).unwrap();
    let err = Executor::load(&problem, None).unwrap_err();
    let message = err.to_string();
    assert!(matches!(err, Error::SceneMismatch { .. }), "{message}");
    assert!(message.contains("has (controls button stove4) that the scene lacks"), "{message}");
    assert!(
        message.contains("(controls button stove3) (`controls:` of `button`, line"),
        "{message}"
    );
    let out = planner().args(["run", problem.to_str().unwrap()]).output().unwrap();
    assert_eq!(out.status.code(), Some(31), "{}", stderr_of(&out));
}

/// Sensing noise is not a bad file: at 5 mm of position noise the first observation of seeds 5,
/// 15 and 26 flickered a fact and the run exited 31 ("the scene does not match the problem");
/// the initial facts are now settled over a few observations, and the run starts.
#[test]
fn sensing_noise_does_not_make_a_good_problem_a_bad_file() {
    let (dir, problem) = kitchen_copy();
    let scene = dir.path().join("scene.yaml");
    let text = std::fs::read_to_string(&scene).unwrap();
    let noisy = text.replace("position_noise: 0.001", "position_noise: 0.005");
    assert_ne!(noisy, text);
    std::fs::write(&scene, noisy).unwrap();
    for seed in ["5", "15", "26"] {
        let args = ["run", problem.to_str().unwrap(), "--seed", seed, "--max-time", "0.1"];
        let out = planner().args(args).output().unwrap();
        // The run starts and ends at its time limit (1), not as a bad file (31).
        assert_eq!(out.status.code(), Some(1), "seed {seed}: {}", stderr_of(&out));
    }
}

/// A world that persistently disagrees with the problem (here a simulated world whose croissant
/// lies in the pan, the problem's in the dish) ends the run before the first action as its own
/// condition (exit 41 in the CLI, src/exit.rs), not as a bad file.
#[test]
fn a_world_that_disagrees_with_the_problem_after_settling_is_its_own_error() {
    let (dir, problem) = kitchen_copy();
    let executor = Executor::load(&problem, None).unwrap();
    let text = std::fs::read_to_string(dir.path().join("scene.yaml")).unwrap();
    let moved = text.replacen("    on: dish\n", "    on: pan\n", 1);
    let world = sim::Scene::from_yaml_str(&moved, "moved.yaml").unwrap();
    let mut robot = executor::robot::SimulatedRobot::new(&world, 0, None);
    let stop = std::sync::atomic::AtomicBool::new(false);
    let config = executor::RunConfig::default();
    let err = executor.run_on(&mut robot, &config, &mut (), &stop).unwrap_err();
    let message = err.to_string();
    assert!(matches!(err, Error::WorldMismatch { readings: 9, .. }), "{message}");
    assert!(message.contains("(in croissant pan)"), "{message}");
}

/// Bytes that are not UTF-8 in a scene, schedule or robot file are refused at their line and
/// column (exit 31), as skills.yaml's are.
#[test]
fn invalid_utf8_in_scene_schedule_and_robot_files_is_placed() {
    let (dir, problem) = kitchen_copy();
    let bad = |name: &str| {
        let path = dir.path().join(name);
        std::fs::write(&path, b"name: x\n# caf\xe9\n").unwrap();
        path
    };
    let problem = problem.to_str().unwrap();
    let schedule = bad("schedule.yaml");
    let robot = bad("bad-robot.yaml");
    let cases: [(Vec<&str>, &str); 2] = [
        (vec!["run", problem, "--perturb", schedule.to_str().unwrap()], "schedule.yaml:2:6:"),
        (
            vec!["run", problem, "--robot", "ros2", "--robot-config", robot.to_str().unwrap()],
            "bad-robot.yaml:2:6:",
        ),
    ];
    for (args, place) in cases {
        let out = planner().args(&args).output().unwrap();
        let stderr = stderr_of(&out);
        assert_eq!(out.status.code(), Some(31), "{args:?}: {stderr}");
        assert!(stderr.contains(place) && stderr.contains("not UTF-8 text (byte 13)"), "{stderr}");
    }
    let scene = bad("scene.yaml");
    let err = Executor::load(Path::new(problem), None).unwrap_err();
    assert!(err.to_string().contains(&format!("{}:2:6: not UTF-8", scene.display())), "{err}");
}

/// A skill cache whose demonstration summaries were edited (a path point moved to -0.5, an
/// event's relation set to 65536 m) while the hashes still match is not used: the skill is
/// relearned and the cache rewritten, instead of the edited values steering the arm.
#[test]
fn an_edited_skill_cache_is_relearned_not_used() {
    let (dir, problem) = kitchen_copy();
    Executor::load(&problem, None).unwrap();
    let cache = dir.path().join(".cache").join("grasp.skill.json");
    let learned = std::fs::read_to_string(&cache).unwrap();
    let path_at = learned.find("\"relation_path\": [").expect("a relation path") + 18;
    let first =
        path_at + learned[path_at..].find(|c: char| c == '-' || c.is_ascii_digit()).unwrap();
    let end = first + learned[first..].find([',', ']']).unwrap();
    let events_at = learned.find("\"relation\":[").expect("an event relation") + 12;
    let (a, b) = (events_at.min(first), events_at.max(first));
    assert!(a < b);
    for edit in [format!("{}-0.5{}", &learned[..first], &learned[end..]), {
        let stop = events_at + learned[events_at..].find([',', ']']).unwrap();
        format!("{}65536{}", &learned[..events_at], &learned[stop..])
    }] {
        assert_ne!(edit, learned);
        std::fs::write(&cache, &edit).unwrap();
        Executor::load(&problem, None).unwrap();
        assert_eq!(std::fs::read_to_string(&cache).unwrap(), learned, "relearned and rewritten");
    }
}
