//! Pose -> twist latency against the independent arm, a benchmark, not a test: the CycloneDDS
//! fake arm (`ros2/tests/fake_robot.py`, Python) times each step from its end-effector pose
//! written to the twist answering it taken, while a `Ros2Robot` (rustdds) runs control cycles
//! against it (observe, a zero twist, the gripper held open, advance: the executor's own work per
//! cycle, a few microseconds, is left out), 1000 steps through each of the arm's interfaces
//! (`default`: robot.yaml's default topics; `tf`: the end-effector through a three-link TF chain
//! and best-effort motion capture, read with domains/kitchen/robot.tf.yaml). Beside them, in the
//! same run, the CycloneDDS echo floor: the same Python, message types, QoS and polling on both
//! sides (`bench/ros2/cyclone_echo.py`), so what the arm adds over it is our side.
//!
//! Needs the CDR peer's venv (`target/cdr-peer-venv`, made by the tests or `bench/ros2/peer.sh`)
//! and a private network namespace for DDS discovery, as `bench/ros2/peer.sh` runs it
//! (`cargo bench --bench latency -- peer`: a part of the latency benchmark's binary, so that
//! building every target, as CI does, links no second benchmark).

use crate::fake_robot_scene;

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::Duration;

use executor::{Robot, snapshot::Snapshot};
use planner_ros2::{RobotConfig, Ros2Robot, robot_config::RobotFile};

const STEPS: usize = 1000;
/// Steps left out at the start of each run: discovery and the first matches.
const WARMUP: usize = 20;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn python() -> PathBuf {
    std::env::var_os("PEER_PYTHON").map_or_else(
        || {
            std::env::var_os("CARGO_TARGET_DIR")
                .map_or_else(|| root().join("target"), PathBuf::from)
                .join("cdr-peer-venv/bin/python")
        },
        PathBuf::from,
    )
}

/// A child killed when dropped.
struct Killed(Child);

impl Drop for Killed {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

fn summary(mut ms: Vec<f64>) -> String {
    if ms.is_empty() {
        return "no samples".into();
    }
    ms.sort_by(f64::total_cmp);
    let at = |p: f64| ms[(((ms.len() - 1) as f64) * p).round() as usize];
    format!(
        "median {:.3} ms, p99 {:.3} ms, max {:.3} ms ({} samples)",
        at(0.5),
        at(0.99),
        ms[ms.len() - 1],
        ms.len()
    )
}

fn echo_floor() -> Result<Vec<f64>, Box<dyn std::error::Error>> {
    let script = root().join("bench/ros2/cyclone_echo.py");
    let _echo = Killed(Command::new(python()).arg(&script).arg("echo").spawn()?);
    let ping = Command::new(python()).arg(&script).args(["ping", &STEPS.to_string()]).output()?;
    if !ping.status.success() {
        return Err(format!("the echo's ping: {}", String::from_utf8_lossy(&ping.stderr)).into());
    }
    Ok(String::from_utf8(ping.stdout)?.lines().filter_map(|l| l.parse().ok()).collect())
}

fn against_the_arm(interface: &str) -> Result<Vec<f64>, Box<dyn std::error::Error>> {
    let dir = tempfile::tempdir()?;
    let scene_yaml = root().join("domains/kitchen/scene.yaml");
    let log = dir.path().join("latency.txt");
    let mut scene = fake_robot_scene::scene_json(&scene_yaml, interface);
    scene["latency_log"] = log.to_str().ok_or("a UTF-8 temp path")?.into();
    let scene_json = dir.path().join("scene.json");
    std::fs::write(&scene_json, scene.to_string())?;
    let arm = Killed(
        Command::new(python())
            .arg(root().join("ros2/tests/fake_robot.py"))
            .arg(&scene_json)
            .stdout(Stdio::null())
            .spawn()?,
    );
    let world = sim::Scene::from_yaml_file(&scene_yaml)?.description();
    let file = match interface {
        "tf" => RobotConfig::from_file(&root().join("domains/kitchen/robot.tf.yaml"))?,
        _ => RobotFile::defaults(),
    };
    let mut robot = Ros2Robot::connect(file.resolve(&world)?, &world)?;
    let mut snapshot = Snapshot::empty();
    let mut perturbed = Vec::new();
    for _ in 0..STEPS + WARMUP {
        robot.observe(&mut snapshot)?;
        robot.move_end_effector(nalgebra::Vector3::zeros())?;
        robot.drive_gripper(100.0)?;
        robot.advance(&mut perturbed)?;
    }
    drop(robot);
    // The arm's last lines are flushed line by line; give it a moment before it is killed.
    std::thread::sleep(Duration::from_millis(100));
    drop(arm);
    let ms: Vec<f64> =
        std::fs::read_to_string(&log)?.lines().filter_map(|l| l.parse().ok()).collect();
    Ok(ms.into_iter().skip(WARMUP).take(STEPS).collect())
}

fn load() -> String {
    std::fs::read_to_string("/proc/loadavg").unwrap_or_default().trim().to_string()
}

/// Runs the benchmark, printing its figures.
pub fn main() -> Result<(), Box<dyn std::error::Error>> {
    println!("load average before: {}", load());
    let floor = echo_floor()?;
    println!("CycloneDDS echo floor (Python <-> Python): {}", summary(floor));
    for interface in ["default", "tf"] {
        let ms = against_the_arm(interface)?;
        println!("pose -> twist, fake_robot.py ({interface}) <-> Ros2Robot: {}", summary(ms));
    }
    let floor = echo_floor()?;
    println!("CycloneDDS echo floor again: {}", summary(floor));
    println!("load average after: {}", load());
    Ok(())
}
