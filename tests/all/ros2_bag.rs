//! `planner learn --demos BAG.mcap`: a demonstration recorded as a ROS 2 bag (rosbag2's MCAP
//! storage, CDR messages), written by an independent writer (the Python `rosbags` package,
//! `ros2/tests/bag_writer.py`, in a venv under `target/` made on first use), learns the same skill
//! as the `planner demo` recording it was made from. Where Python's venv or pip are missing it fails
//! under `CI=true`, and elsewhere skips, saying why.

#![allow(clippy::unwrap_used)] // test helpers unwrap like the tests they serve

use std::path::{Path, PathBuf};
use std::process::Command;

const PLANNER: &str = env!("CARGO_BIN_EXE_planner");
const ROSBAGS: &str = "rosbags==0.11.9";
const DEMO: &str = "domains/kitchen/demos/grasp/grasp-0.mcap";

/// The writer's Python for `test`, or `None` when it cannot be made (a failure under CI:
/// `tests/support/environment.rs`).
fn writer_for(test: &str) -> Option<PathBuf> {
    crate::environment::python_for(test, "bag-writer-venv", "rosbags.rosbag2", ROSBAGS)
}

/// `planner learn`'s summary line without the output path.
fn learn(args: &[&str], output: &Path) -> String {
    let out = Command::new(PLANNER).arg("learn").args(args).arg("-o").arg(output).output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(out.status.success(), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
    stdout.split("; wrote").next().unwrap().to_string()
}

/// The demonstration `demo` (a `planner demo` MCAP) written as a rosbag2 MCAP by the
/// independent writer, in `dir`: the bag's `.mcap` file.
fn bag_of(python: &Path, demo: &Path, dir: &Path) -> PathBuf {
    let demo = skills::Demonstration::read_mcap(demo).unwrap();
    let samples: Vec<serde_json::Value> = demo
        .samples
        .iter()
        .map(|s| {
            let objects: serde_json::Map<String, serde_json::Value> = s
                .objects
                .iter()
                .map(|(n, p)| (n.clone(), serde_json::json!([p.x, p.y, p.z])))
                .collect();
            serde_json::json!({
                "t": s.t,
                "end_effector": [s.end_effector.x, s.end_effector.y, s.end_effector.z],
                "openness": s.openness,
                "objects": objects,
                "states": s.states,
            })
        })
        .collect();
    let json = dir.join("samples.json");
    std::fs::write(&json, serde_json::to_string(&samples).unwrap()).unwrap();
    let bag = dir.join("bag");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("ros2/tests/bag_writer.py");
    let out = Command::new(python).arg(&script).arg(&json).arg(&bag).output().unwrap();
    assert!(out.status.success(), "the writer: {}", String::from_utf8_lossy(&out.stderr));
    std::fs::read_dir(&bag)
        .unwrap()
        .map(|e| e.unwrap().path())
        .find(|p| p.extension().is_some_and(|e| e == "mcap"))
        .expect("rosbags wrote an .mcap file")
}

#[test]
fn a_grasp_recorded_as_a_rosbag2_mcap_by_rosbags_learns_the_skill_of_its_source_demo() {
    let Some(python) = writer_for(
        "ros2_bag::a_grasp_recorded_as_a_rosbag2_mcap_by_rosbags_learns_the_skill_of_its_source_demo",
    ) else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let demo = skills::Demonstration::read_mcap(DEMO).unwrap();
    let mcap = bag_of(&python, Path::new(DEMO), dir.path());

    let from_demo = learn(&["--demos", DEMO], &dir.path().join("demo.skill.json"));
    let mcap_arg = mcap.to_str().unwrap();
    let from_bag =
        learn(&["--demos", mcap_arg, "--effect", &demo.effect], &dir.path().join("bag.skill.json"));
    assert_eq!(from_bag, from_demo, "the bag's skill against the source demo's");

    // Without the effect label a bag is refused (36), a bag in another frame is a bad file (31).
    let out = Command::new(PLANNER)
        .args(["learn", "--demos", mcap_arg, "-o"])
        .arg(dir.path().join("x.json"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(36), "{}", String::from_utf8_lossy(&out.stderr));
    let map = dir.path().join("robot.yaml");
    std::fs::write(&map, "base_frame: world\n").unwrap();
    let out = Command::new(PLANNER)
        .args(["learn", "--demos", mcap_arg, "--effect", "grasped", "--robot-config"])
        .arg(&map)
        .arg("-o")
        .arg(dir.path().join("x.json"))
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(31), "{stderr}");
    assert!(stderr.contains("expected `world`"), "{stderr}");
}

/// A bag in a domain folder's `demos/<skill>/` is a demonstration like the others, told by its
/// content: `planner run` learns the skill from it (labelled by the binding's fixed effect,
/// read through the folder's robot.yaml), and `planner learn --domain` makes the same file.
#[test]
fn a_rosbag_in_a_demos_folder_is_learned_by_run_and_learn_domain() {
    let Some(python) =
        writer_for("ros2_bag::a_rosbag_in_a_demos_folder_is_learned_by_run_and_learn_domain")
    else {
        return;
    };
    let (dir, problem) = crate::run_errors::kitchen_copy();
    let fetch = dir.path().join("demos/fetch");
    let before = dir.path().join("before");
    let out = Command::new(PLANNER)
        .args(["learn", "fetch", "--domain"])
        .arg(dir.path())
        .arg("-o")
        .arg(&before)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    // fetch-0.mcap becomes a bag under the same name: the same place in the sorted demos.
    let scratch = tempfile::tempdir().unwrap();
    let bag = bag_of(&python, &fetch.join("fetch-0.mcap"), scratch.path());
    std::fs::copy(&bag, fetch.join("fetch-0.mcap")).unwrap();
    assert_eq!(
        executor::demo_reader::DemoFormat::of_file(&fetch.join("fetch-0.mcap")).unwrap(),
        executor::demo_reader::DemoFormat::Rosbag2
    );

    let out = Command::new(PLANNER).arg("run").arg(&problem).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let cache = dir.path().join(".cache/fetch.skill.json");
    let run_skill = std::fs::read(&cache).expect("the run learned fetch from its demos");
    let after = dir.path().join("after");
    let out = Command::new(PLANNER)
        .args(["learn", "fetch", "--domain"])
        .arg(dir.path())
        .arg("-o")
        .arg(&after)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(std::fs::read(after.join("fetch.skill.json")).unwrap() == run_skill);

    // The bag stands for the recording it was made from: the same effects, contexts and
    // networks; only the demonstrations' hashes differ.
    let json = |bytes: &[u8]| serde_json::from_slice::<serde_json::Value>(bytes).unwrap();
    let (from_bag, from_mcap) =
        (json(&run_skill), json(&std::fs::read(before.join("fetch.skill.json")).unwrap()));
    for key in ["effects", "contexts", "networks"] {
        assert_eq!(from_bag[key], from_mcap[key], "{key}");
    }
    assert_ne!(from_bag["demos"], from_mcap["demos"]);
}
