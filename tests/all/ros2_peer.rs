//! The kitchen task against an independent robot: `ros2/tests/fake_robot.py`, a fake arm written
//! in Python on CycloneDDS (PyPI `cyclonedds`, the DDS of ROS 2's rmw_cyclonedds) that publishes
//! the poses, the gripper's joint and the attributes and integrates the twists it receives, with
//! the kitchen's rules in a few lines each (its docstring). So `planner run --robot ros2` reaches
//! the goal over a DDS stack and a world model that share no code with ours. The arm publishes as
//! real drivers do (its `tf` interface, read by exactly `domains/kitchen/robot.tf.yaml`, the file
//! docs/ros2.md shows): the end-effector only through a TF chain of three links, one static on
//! transient-local /tf_static; the objects from best-effort "motion capture" in frame `world`,
//! placed through /tf_static; no `pressed` topic. The default topics are run against our own
//! served simulator (`ros2_robot`). Then the same arm is read wrongly (a tool frame nobody
//! publishes, a reliable reader of best-effort motion capture): exit 40 naming both. Runs in a
//! private network namespace (see `ros2_robot`); fails under `CI=true`, and elsewhere skips saying
//! why, where namespaces or Python's venv and pip are missing. The venv is the CDR peer's, under
//! `target/`.

#![allow(clippy::unwrap_used)] // test helpers unwrap like the tests they serve

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use super::ros2_robot::in_private_network;

const PLANNER: &str = env!("CARGO_BIN_EXE_planner");
/// The CDR peer's pinned CycloneDDS (ros2/tests/all/cdr_peer.rs), in the same venv.
const CYCLONEDDS: &str = "cyclonedds==11.0.1";

/// The venv's Python with CycloneDDS importable, made as needed; or why not.
fn peer_python() -> Result<PathBuf, String> {
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("target"), PathBuf::from);
    let python = target.join("cdr-peer-venv/bin/python");
    let ok = |c: &mut Command| c.output().is_ok_and(|o| o.status.success());
    if !python.is_file()
        && !ok(Command::new("python3").args(["-m", "venv"]).arg(python.join("../..")))
    {
        return Err("python3 -m venv failed".into());
    }
    if !ok(Command::new(&python).args(["-c", "import cyclonedds.idl"]))
        && !ok(Command::new(&python).args(["-m", "pip", "install", "--quiet", CYCLONEDDS]))
    {
        return Err(format!("pip install {CYCLONEDDS} failed"));
    }
    Ok(python)
}

/// The robot.yaml of the run, which docs/ros2.md shows.
const ROBOT_TF_YAML: &str = "domains/kitchen/robot.tf.yaml";

#[test]
fn the_ros2_guide_shows_the_tf_robot_yaml_as_it_is() {
    let file = std::fs::read_to_string(ROBOT_TF_YAML).unwrap();
    let guide = std::fs::read_to_string("docs/ros2.md").unwrap();
    assert!(guide.contains(&format!("```yaml\n{file}```")), "docs/ros2.md lacks {ROBOT_TF_YAML}");
}

#[test]
fn the_kitchen_reaches_its_goal_against_a_cyclonedds_fake_robot() {
    // The venv first, outside: pip needs the network the namespace does not have.
    let python = match peer_python() {
        Ok(python) => python,
        Err(why) => {
            let why = format!("no CycloneDDS peer (needs python3 with venv and pip): {why}");
            crate::environment::cannot_run(
                "ros2_peer::the_kitchen_reaches_its_goal_against_a_cyclonedds_fake_robot",
                &why,
            );
            return;
        }
    };
    if !in_private_network(
        "ros2_peer",
        "the_kitchen_reaches_its_goal_against_a_cyclonedds_fake_robot",
    ) {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    // The skills are learned first, in the test's own copy of the kitchen, so that the timed
    // part is the run alone. (Runs that sat silent until the 180 s deadline were the arm and
    // the run each waiting for the other after the first twist went out before DDS had matched
    // the arm's reader; the robot now sends its commands again while it waits: `ros2_robot`'s
    // `an_arm_that_never_steps_...` test.)
    let (kitchen, problem) = super::run_errors::kitchen_copy();
    let learned =
        Command::new(PLANNER).args(["learn", "--domain"]).arg(kitchen.path()).output().unwrap();
    assert!(learned.status.success(), "{}", String::from_utf8_lossy(&learned.stderr));
    let scene = dir.path().join("scene.json");
    let json = crate::fake_robot_scene::scene_json("domains/kitchen/scene.yaml".as_ref(), "tf");
    std::fs::write(&scene, json.to_string()).unwrap();
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("ros2/tests/fake_robot.py");
    let peer_err = dir.path().join("peer.err");
    let mut peer = Peer(
        Command::new(&python)
            .arg(&script)
            .arg(&scene)
            .stdout(Stdio::null())
            .stderr(std::fs::File::create(&peer_err).unwrap())
            .spawn()
            .unwrap(),
    );
    let tf_yaml = Path::new(env!("CARGO_MANIFEST_DIR")).join(ROBOT_TF_YAML);
    let (finished, out) = run_against(&mut peer.0, &problem, &tf_yaml);
    let peer_said = || std::fs::read_to_string(&peer_err).unwrap();
    // Everything either side said, so that a run that does not finish can be told apart.
    assert!(
        finished,
        "the run did not finish; the peer says: {}; the run's stderr: {}; its stdout: {}",
        peer_said(),
        String::from_utf8_lossy(&out.stderr),
        String::from_utf8_lossy(&out.stdout)
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    let report: serde_json::Value = serde_json::from_slice(&out.stdout)
        .unwrap_or_else(|e| panic!("no JSON report ({e}): {stderr}\npeer: {}", peer_said()));
    assert_eq!(report["goal_reached"], true, "{}\npeer: {}", report["end_reason"], peer_said());

    // The same arm read wrongly: a tool frame nothing publishes, and a reliable reader of the
    // best-effort motion capture (which DDS does not match): both named, exit 40, in 2 s.
    let text = std::fs::read_to_string(&tf_yaml).unwrap();
    let wrong = text
        .replace("child_frame_id: tool0", "child_frame_id: tool1")
        .replace("reliability: best_effort", "reliability: reliable")
        + "connect_timeout: 2\n";
    let wrong_yaml = dir.path().join("robot.wrong.yaml");
    std::fs::write(&wrong_yaml, wrong).unwrap();
    let (finished, out) = run_against(&mut peer.0, &problem, &wrong_yaml);
    drop(peer);
    let stderr = super::ros2_robot::one_line(&String::from_utf8_lossy(&out.stderr));
    assert!(finished, "{stderr}\npeer: {}", peer_said());
    assert_eq!(out.status.code(), Some(40), "{stderr}");
    assert!(
        stderr.contains("the end-effector pose /tf (tool1) (no transform from `tool1`"),
        "{stderr}"
    );
    assert!(
        stderr.contains("no TF topic has `tool1`; `base_link`'s chain ends at `world`"),
        "{stderr}"
    );
    assert!(stderr.contains("`croissant`'s pose /croissant/pose"), "{stderr}");
    assert!(!stderr.contains("`pan`'s pose"), "best-effort readers hear the rest: {stderr}");
}

/// The fake arm, killed when dropped (a failed assertion too).
struct Peer(std::process::Child);

impl Drop for Peer {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// Runs `planner run PROBLEM --robot ros2 --json --robot-config CONFIG` against the running
/// `peer`; whether it ended within 180 s (the peer still up), and its output.
fn run_against(
    peer: &mut std::process::Child,
    problem: &Path,
    config: &Path,
) -> (bool, std::process::Output) {
    let mut run = Command::new(PLANNER)
        .arg("run")
        .arg(problem)
        .args(["--robot", "ros2", "--json", "--robot-config"])
        .arg(config)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let started = Instant::now();
    let finished = loop {
        if run.try_wait().unwrap().is_some() {
            break true;
        }
        if started.elapsed() > Duration::from_secs(180) || peer.try_wait().unwrap().is_some() {
            break false;
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let _ = run.kill();
    (finished, run.wait_with_output().unwrap())
}
