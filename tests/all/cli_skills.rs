//! `planner learn` and `planner skill show|eval` through the binary.

use std::path::{Path, PathBuf};

use assert_cmd::Command;
use predicates::prelude::*;

fn planner() -> Command {
    Command::cargo_bin("planner").expect("the planner binary is built by cargo test")
}

/// Three synthetic reach demonstrations written as MCAP files.
fn write_demos(dir: &Path) -> Vec<PathBuf> {
    skills::synthetic::reach_demos(3, 7, "reached")
        .iter()
        .enumerate()
        .map(|(k, demo)| {
            let path = dir.join(format!("reach-{k}.mcap"));
            demo.write_mcap(&path).expect("write demo");
            path
        })
        .collect()
}

fn learn(dir: &Path, extra: &[&str]) -> PathBuf {
    let skill = dir.join("reach.skill.json");
    let mut cmd = planner();
    cmd.arg("learn").arg("--demos").args(write_demos(dir)).arg("-o").arg(&skill).args(extra);
    cmd.assert().success().stdout(predicate::str::contains("effects reached"));
    skill
}

#[test]
fn learn_show_and_eval_a_skill() {
    let dir = tempfile::tempdir().expect("tempdir");
    let skill = learn(dir.path(), &[]);
    planner()
        .args(["skill", "show"])
        .arg(&skill)
        .assert()
        .success()
        .stdout(predicate::str::contains("reference object: croissant"))
        .stdout(predicate::str::contains("coarse network: P=8 Q=0.40 m"))
        .stdout(predicate::str::contains("move_dist"))
        .stdout(predicate::str::contains("coverage"));
    let out = planner().args(["skill", "show", "--json"]).arg(&skill).output().expect("run");
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("show --json");
    assert_eq!(json["networks"][1]["distance_bins"], 15);

    let eval = |seed: &str| {
        planner()
            .args(["skill", "eval"])
            .arg(&skill)
            .args(["--starts", "20", "--seed", seed, "--json"])
            .output()
            .expect("run")
    };
    let first = eval("3");
    assert!(first.status.success(), "{}", String::from_utf8_lossy(&first.stderr));
    let reports: serde_json::Value = serde_json::from_slice(&first.stdout).expect("eval --json");
    let rate = reports[0]["success_rate"].as_f64().expect("success_rate");
    assert!(rate >= 0.95, "success rate {rate}");
    assert!(reports[0]["final_error"]["median"].as_f64().expect("median") <= 0.01);
    assert_eq!(first.stdout, eval("3").stdout, "same seed, same output");
}

#[test]
fn learned_structure_and_min_success() {
    let dir = tempfile::tempdir().expect("tempdir");
    let skill = learn(dir.path(), &["--structure", "learned", "--states", "grasped"]);
    planner()
        .args(["skill", "show"])
        .arg(&skill)
        .assert()
        .success()
        .stdout(predicate::str::contains("structure: Learned"));
    // An impossible bar gives the negative answer, exit 1.
    planner()
        .args(["skill", "eval"])
        .arg(&skill)
        .args(["--starts", "3", "--max-moves", "1", "--min-success", "1"])
        .assert()
        .code(1);
}

#[test]
fn csv_demonstrations_are_learned() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut paths = Vec::new();
    for (k, demo) in skills::synthetic::reach_demos(2, 9, "reached").iter().enumerate() {
        let mut text =
            String::from("t,ee_x,ee_y,ee_z,openness,croissant_x,croissant_y,croissant_z\n");
        for s in &demo.samples {
            let (e, o) = (s.end_effector, s.objects["croissant"]);
            text.push_str(&format!(
                "{},{},{},{},{},{},{},{}\n",
                s.t, e.x, e.y, e.z, s.openness, o.x, o.y, o.z
            ));
        }
        let path = dir.path().join(format!("d{k}.csv"));
        std::fs::write(&path, text).expect("write");
        paths.push(path);
    }
    let skill = dir.path().join("csv.skill.json");
    planner()
        .arg("learn")
        .arg("--demos")
        .args(&paths)
        .args(["--effect", "reached", "-o"])
        .arg(&skill)
        .assert()
        .success();
    assert!(skill.exists());
    // Without an effect label the CSV is refused, naming the file.
    planner()
        .arg("learn")
        .arg("--demos")
        .arg(&paths[0])
        .arg("-o")
        .arg(&skill)
        .assert()
        .code(31)
        .stderr(predicate::str::contains("d0.csv"))
        .stderr(predicate::str::contains("effect"));
}

#[test]
fn bad_inputs_have_their_exit_codes() {
    let dir = tempfile::tempdir().expect("tempdir");
    let bad = dir.path().join("broken.mcap");
    std::fs::write(&bad, b"not an mcap file").expect("write");
    let out = dir.path().join("x.json");
    planner()
        .arg("learn")
        .arg("--demos")
        .arg(&bad)
        .arg("-o")
        .arg(&out)
        .assert()
        .code(31)
        .stderr(predicate::str::contains("broken.mcap"));

    let skill = learn(dir.path(), &[]);
    let text = std::fs::read_to_string(&skill).expect("read");
    let v1 = dir.path().join("v1.json");
    let current = format!("\"format_version\": {}", skills::skill_file::SKILL_FORMAT_VERSION);
    std::fs::write(&v1, text.replacen(&current, "\"format_version\": 1", 1)).expect("write");
    planner()
        .args(["skill", "show"])
        .arg(&v1)
        .assert()
        .code(34)
        .stderr(predicate::str::contains("format version 1"));

    planner()
        .arg("learn")
        .arg("--demos")
        .args(write_demos(dir.path()))
        .args(["--reference", "pan", "-o"])
        .arg(&out)
        .assert()
        .code(31)
        .stderr(predicate::str::contains("`pan`"));
    planner()
        .arg("learn")
        .arg("--demos")
        .args(write_demos(dir.path()))
        .args(["--coarse-positions", "1", "-o"])
        .arg(&out)
        .assert()
        .code(36);
    planner().args(["learn", "-o"]).arg(&out).assert().code(2);
}

/// `skill eval` replays a demonstration's state switch: a release learned from synthetic
/// demonstrations succeeds once `grasped` turns false where the demonstrations opened the
/// gripper, and mostly fails with `--no-replay`, which holds the states fixed.
#[test]
fn eval_replays_the_demonstrations_state_switches() {
    let dir = tempfile::tempdir().expect("tempdir");
    let demos: Vec<PathBuf> = skills::synthetic::release_demos(4, 21)
        .iter()
        .enumerate()
        .map(|(k, demo)| {
            let path = dir.path().join(format!("release-{k}.mcap"));
            demo.write_mcap(&path).expect("write demo");
            path
        })
        .collect();
    let skill = dir.path().join("release.skill.json");
    planner()
        .arg("learn")
        .arg("--demos")
        .args(&demos)
        .args(["--reference", "pan", "--states", "grasped", "-o"])
        .arg(&skill)
        .assert()
        .success();
    let rate = |extra: &[&str]| {
        let out = planner()
            .args(["skill", "eval"])
            .arg(&skill)
            .args(["--starts", "30", "--seed", "2", "--json"])
            .args(extra)
            .output()
            .expect("run");
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let reports: serde_json::Value = serde_json::from_slice(&out.stdout).expect("json");
        reports[0]["success_rate"].as_f64().expect("success_rate")
    };
    let replayed = rate(&[]);
    assert!(replayed >= 0.95, "replayed {replayed}");
    let fixed = rate(&["--no-replay"]);
    assert!(fixed <= 0.5, "fixed {fixed}");
    planner()
        .args(["skill", "eval"])
        .arg(&skill)
        .arg("--switch-tolerance=-1")
        .assert()
        .failure()
        .stderr(predicate::str::contains("switch_tolerance"));
}

/// A copy of the kitchen domain folder (its files and demos, no cache) in a temporary folder.
fn kitchen_folder() -> tempfile::TempDir {
    crate::run_errors::kitchen_copy().0
}

#[test]
fn learn_from_a_domain_folders_bindings_fills_the_executors_cache() {
    let kitchen = kitchen_folder();
    planner()
        .arg("learn")
        .arg("--domain")
        .arg(kitchen.path())
        .assert()
        .success()
        .stdout(predicate::str::contains("learned `grasp` (actions grasp, pick) from 12"))
        .stdout(predicate::str::contains("learned `press` (actions press-off, press-on)"))
        .stdout(predicate::str::contains("states [grasped, temperature]"));
    let cache = kitchen.path().join(".cache");
    for skill in ["grasp", "press", "release"] {
        let path = cache.join(format!("{skill}.skill.json"));
        let learned = skills::Skill::load(&path).expect("a skill file in the cache");
        assert_eq!(learned.config().reference, "target");
    }
    // set-on is bound with `tool: c`: learned from the carried container, which `skill show`
    // says; the executor then reads the cache as it is (the hashes are the recorded files').
    let set_on = cache.join("set-on.skill.json");
    let learned = skills::Skill::load(&set_on).expect("set-on learned");
    assert_eq!(learned.config().tool.as_deref(), Some(skills::tool_point::TOOL_OBJECT));
    planner()
        .args(["skill", "show"])
        .arg(&set_on)
        .assert()
        .success()
        .stdout(predicate::str::contains("relation measured from: `held`"));
    let set_on_before = std::fs::read(&set_on).expect("read");
    // The executor takes them as they are: same demos, same configuration.
    let before = std::fs::read(cache.join("grasp.skill.json")).expect("read");
    executor::Executor::load(&kitchen.path().join("heat_croissant.pddl"), None).expect("loads");
    assert_eq!(std::fs::read(cache.join("grasp.skill.json")).expect("read"), before);
    assert_eq!(std::fs::read(&set_on).expect("read"), set_on_before, "no relearning");

    // One action, into another folder.
    let out = kitchen.path().join("out");
    planner()
        .arg("learn")
        .arg("--domain")
        .arg(kitchen.path())
        .args(["release", "-o"])
        .arg(&out)
        .assert()
        .success()
        .stdout(predicate::str::contains("learned `release` (actions release)"));
    assert!(out.join("release.skill.json").is_file());
    assert!(!out.join("grasp.skill.json").exists());
}

#[test]
fn learn_from_a_domain_folder_refuses_unknown_actions_and_missing_demos() {
    let kitchen = kitchen_folder();
    let learn = |action: &str| {
        let mut cmd = planner();
        cmd.arg("learn").arg(action).arg("--domain").arg(kitchen.path());
        cmd
    };
    learn("juggle").assert().code(36).stderr(
        predicate::str::contains("`juggle`").and(predicate::str::contains("no such action")),
    );
    learn("heat").assert().code(36).stderr(predicate::str::contains("no skill moves"));
    planner()
        .args(["learn", "grasp", "-o", "x.json"])
        .assert()
        .failure()
        .stderr(predicate::str::contains("--domain"));
    std::fs::remove_dir_all(kitchen.path().join("demos/release")).expect("remove demos");
    learn("release").assert().code(31).stderr(predicate::str::contains("demos/release"));
    let empty = tempfile::tempdir().expect("temp dir");
    planner()
        .arg("learn")
        .arg("--domain")
        .arg(empty.path())
        .assert()
        .code(31)
        .stderr(predicate::str::contains("domain.pddl"));
}

/// Issue 14: numeric flags have upper bounds, checked by the library's config builders; a flag
/// out of range exits 36 and names the parameter, before any work is done.
#[test]
fn numeric_flags_out_of_range_exit_36() {
    let dir = tempfile::tempdir().expect("tempdir");
    let demos = write_demos(dir.path());
    let out = dir.path().join("never.skill.json");
    for (flag, value, name) in [
        ("--demo-move-weight", "4294967295", "demo_move_weight"),
        ("--waypoints", "1000000", "waypoints"),
        ("--neighbours", "65535", "neighbours"),
    ] {
        planner()
            .arg("learn")
            .arg("--demos")
            .args(&demos)
            .args([flag, value, "-o"])
            .arg(&out)
            .assert()
            .code(36)
            .stderr(predicate::str::contains(name));
    }
    assert!(!out.exists());
    let skill = learn(dir.path(), &["--waypoints", "4", "--coarse-positions", "4"]);
    for (flag, value, name) in [
        ("--starts", "0", "starts"),
        ("--starts", "1000000", "starts"),
        ("--spread", "1e308", "spread"),
        ("--max-moves", "18446744073709551615", "max_moves"),
        ("--max-step", "0", "max_step"),
        ("--attach-tolerance", "2", "attach_tolerance"),
    ] {
        planner()
            .args(["skill", "eval"])
            .arg(&skill)
            .args([flag, value])
            .assert()
            .code(36)
            .stderr(predicate::str::contains(name).and(predicate::str::contains("NaN").not()));
    }
}

/// Issue 14: a skill file whose JSON is valid but whose values are out of range is refused with
/// its file and field (exit 31).
#[test]
fn a_skill_file_with_a_value_out_of_range_is_refused() {
    let dir = tempfile::tempdir().expect("tempdir");
    let skill = learn(dir.path(), &["--waypoints", "4", "--coarse-positions", "4"]);
    let text = std::fs::read_to_string(&skill).expect("read");
    let mut value: serde_json::Value = serde_json::from_str(&text).expect("json");
    value["demos"][0]["path_length"] = serde_json::json!(-1.0);
    std::fs::write(&skill, serde_json::to_string(&value).expect("json")).expect("write");
    planner().args(["skill", "show"]).arg(&skill).assert().code(31).stderr(
        predicate::str::contains("reach.skill.json")
            .and(predicate::str::contains("demos[0].path_length")),
    );
}

/// Issue 14: a corrupted chunk size in an MCAP demo is an input error, not an abort.
#[test]
fn an_mcap_demo_with_a_corrupted_chunk_size_exits_31() {
    let dir = tempfile::tempdir().expect("tempdir");
    let demos = write_demos(dir.path());
    let mut bytes = std::fs::read(&demos[0]).expect("read");
    // The first chunk record (opcode 0x06): its uncompressed_size follows the 9-byte record
    // prefix and two 8-byte time stamps.
    let mut offset = 8;
    while bytes[offset] != 0x06 {
        let length = u64::from_le_bytes(bytes[offset + 1..offset + 9].try_into().expect("8"));
        offset += 9 + length as usize;
    }
    bytes[offset + 25..offset + 33].copy_from_slice(&7_359_493_657_267_810_361u64.to_le_bytes());
    std::fs::write(&demos[0], bytes).expect("write");
    planner()
        .arg("learn")
        .arg("--demos")
        .arg(&demos[0])
        .arg("-o")
        .arg(dir.path().join("never.skill.json"))
        .assert()
        .code(31)
        .stderr(
            predicate::str::contains("reach-0.mcap")
                .and(predicate::str::contains("chunk uncompressed_size")),
        );
}

/// Issue 11: `--fine-within auto` chooses the coarse/fine switch by evaluation; the skill file
/// keeps every candidate's result and `skill show` reports them; a set value says it was set.
#[test]
fn fine_within_auto_is_chosen_by_evaluation_and_shown() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let skill = learn(dir.path(), &["--fine-within", "auto"]);
    let show = planner().args(["skill", "show"]).arg(&skill).output().expect("run");
    let text = String::from_utf8_lossy(&show.stdout);
    assert!(
        text.contains("fine network within: ") && text.contains("chosen by evaluation"),
        "{text}"
    );
    for candidate in
        ["0.030 m", "0.040 m", "0.050 m", "0.075 m", "0.100 m", "0.125 m", "0.150 m", "0.200 m"]
    {
        assert!(text.contains(candidate), "{candidate} missing: {text}");
    }
    let json = planner().args(["skill", "show", "--json"]).arg(&skill).output().expect("run");
    let json: serde_json::Value = serde_json::from_slice(&json.stdout).expect("JSON");
    let chosen = json["fine_switch"]["chosen"].as_f64().expect("a chosen distance");
    assert_eq!(json["fine_within"].as_f64(), Some(chosen));
    let set = learn(dir.path(), &["--fine-within", "0.12"]);
    let show = planner().args(["skill", "show"]).arg(&set).output().expect("run");
    assert!(String::from_utf8_lossy(&show.stdout).contains("fine network within: 0.120 m (set)"));
    planner()
        .arg("learn")
        .arg("--demos")
        .args(write_demos(dir.path()))
        .args(["--fine-within", "near", "-o"])
        .arg(dir.path().join("x.json"))
        .assert()
        .code(2)
        .stderr(predicate::str::contains("must be a distance > 0 or `auto`, got `near`"));
}

/// `fine_within: auto` in skills.yaml (the kitchen's bindings all say it): the distance is
/// chosen by evaluation when the skill is learned (`planner learn --domain` or the first run),
/// kept with its trials in the cached skill, and the executor reuses that cache instead of
/// relearning.
#[test]
fn fine_within_auto_in_a_binding_is_chosen_once_and_cached() {
    let kitchen = kitchen_folder();
    let bindings = std::fs::read_to_string(kitchen.path().join("skills.yaml")).expect("read");
    assert!(bindings.contains("  release:\n    skill: release\n    fine_within: auto\n"));
    planner().arg("learn").arg("--domain").arg(kitchen.path()).arg("release").assert().success();
    let cache = kitchen.path().join(".cache/release.skill.json");
    let learned = skills::Skill::load(&cache).expect("the cached release skill");
    let choice = learned.fine_switch().expect("chosen by evaluation");
    assert_eq!(choice.trials.len(), skills::fine_switch::FINE_WITHIN_CANDIDATES.len());
    assert_eq!(learned.config().fine_within, choice.chosen);
    let before = std::fs::read(&cache).expect("read");
    executor::Executor::load(&kitchen.path().join("heat_croissant.pddl"), None).expect("loads");
    assert_eq!(std::fs::read(&cache).expect("read"), before, "the cache is reused");
}

/// `fine: auto` in skills.yaml (the maze's bindings say it): the fine network's positions are
/// chosen by learning and evaluating each candidate, kept with the trials in the cached skill,
/// printed by `skill show`, and the executor reuses that cache instead of relearning.
#[test]
fn fine_resolution_auto_in_a_binding_is_chosen_once_and_cached() {
    let kitchen = kitchen_folder();
    let path = kitchen.path().join("skills.yaml");
    let bindings = std::fs::read_to_string(&path).expect("read");
    // Press is the kitchen's cheapest skill to learn (4 demonstrations); both its actions.
    let auto = bindings.replace("    skill: press\n", "    skill: press\n    fine: auto\n");
    assert_eq!(auto.matches("fine: auto").count(), 2);
    std::fs::write(&path, auto).expect("write");
    planner().arg("learn").arg("--domain").arg(kitchen.path()).arg("press-on").assert().success();
    let cache = kitchen.path().join(".cache/press.skill.json");
    let learned = skills::Skill::load(&cache).expect("the cached press skill");
    let choice = learned.fine_resolution().expect("chosen by evaluation");
    let tried: Vec<usize> = choice.trials.iter().map(|t| t.positions).collect();
    assert_eq!(tried, skills::fine_resolution::FINE_POSITIONS_CANDIDATES);
    assert_eq!(learned.config().fine.positions, choice.chosen);
    let best = choice.trials.iter().map(|t| t.successes).max();
    assert_eq!(
        best,
        choice.trials.iter().find(|t| t.positions == choice.chosen).map(|t| t.successes)
    );
    // fine_within: auto as well: each candidate had its own distance chosen.
    assert!(learned.fine_switch().is_some());
    planner()
        .args(["skill", "show"])
        .arg(&cache)
        .assert()
        .success()
        .stdout(predicate::str::contains(format!("fine network resolution: P={}", choice.chosen)));
    let before = std::fs::read(&cache).expect("read");
    executor::Executor::load(&kitchen.path().join("heat_croissant.pddl"), None).expect("loads");
    assert_eq!(std::fs::read(&cache).expect("read"), before, "the cache is reused");
}
