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

fn writer_python() -> Result<PathBuf, String> {
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("target"), PathBuf::from);
    let venv = target.join("bag-writer-venv");
    let python = venv.join("bin/python");
    let ok = |c: &mut Command| c.output().is_ok_and(|o| o.status.success());
    if !python.is_file() && !ok(Command::new("python3").args(["-m", "venv"]).arg(&venv)) {
        return Err("python3 -m venv failed".into());
    }
    if !ok(Command::new(&python).args(["-c", "import rosbags.rosbag2"]))
        && !ok(Command::new(&python).args(["-m", "pip", "install", "--quiet", ROSBAGS]))
    {
        return Err(format!("pip install {ROSBAGS} failed"));
    }
    Ok(python)
}

/// `planner learn`'s summary line without the output path.
fn learn(args: &[&str], output: &Path) -> String {
    let out = Command::new(PLANNER).arg("learn").args(args).arg("-o").arg(output).output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(out.status.success(), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
    stdout.split("; wrote").next().unwrap().to_string()
}

#[test]
fn a_grasp_recorded_as_a_rosbag2_mcap_by_rosbags_learns_the_skill_of_its_source_demo() {
    const TEST: &str = "ros2_bag::a_grasp_recorded_as_a_rosbag2_mcap_by_rosbags_learns_the_skill_of_its_source_demo";
    let python = match writer_python() {
        Ok(python) => python,
        Err(why) => {
            let why = format!("no rosbags writer (needs python3 with venv and pip): {why}");
            crate::environment::cannot_run(TEST, &why);
            return;
        }
    };
    crate::environment::ran(TEST);
    let dir = tempfile::tempdir().unwrap();
    let demo = skills::Demonstration::read_mcap(DEMO).unwrap();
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
    let json = dir.path().join("samples.json");
    std::fs::write(&json, serde_json::to_string(&samples).unwrap()).unwrap();
    let bag = dir.path().join("grasp_bag");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("ros2/tests/bag_writer.py");
    let out = Command::new(&python).arg(&script).arg(&json).arg(&bag).output().unwrap();
    assert!(out.status.success(), "the writer: {}", String::from_utf8_lossy(&out.stderr));
    let mcap = std::fs::read_dir(&bag)
        .unwrap()
        .map(|e| e.unwrap().path())
        .find(|p| p.extension().is_some_and(|e| e == "mcap"))
        .expect("rosbags wrote an .mcap file");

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
