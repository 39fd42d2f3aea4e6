//! `planner run --robot ros2` against a served world that contradicts the problem's `:init` (the
//! scene's croissant lies in the pan, the problem's in the dish), persistently: the run settles
//! the first observation over 9 readings and ends before its first action with exit 41, naming
//! the fact, neither a bad file (31: the run's own scene matches the problem) nor a robot fault
//! (40). In a private network namespace (`tests/support/environment.rs`), as `ros2_robot.rs`.

#![allow(clippy::unwrap_used)] // test helpers unwrap like the tests they serve

use std::path::Path;
use std::process::{Child, Command, Stdio};

const PLANNER: &str = env!("CARGO_BIN_EXE_planner");

/// A child process killed when dropped (the server never ends by itself).
struct Killed(Child);

impl Drop for Killed {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

fn planner(dir: &Path, name: &str, args: &[&str]) -> Child {
    Command::new(PLANNER)
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdin(Stdio::null())
        .stdout(std::fs::File::create(dir.join(format!("{name}.out"))).unwrap())
        .stderr(std::fs::File::create(dir.join(format!("{name}.err"))).unwrap())
        .spawn()
        .unwrap()
}

#[test]
fn a_served_world_that_contradicts_the_problem_ends_the_run_with_41_before_any_action() {
    let name = "a_served_world_that_contradicts_the_problem_ends_the_run_with_41_before_any_action";
    if !crate::ros2_robot::in_private_network("world_mismatch", name) {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("domains/kitchen/scene.yaml"),
    )
    .unwrap();
    let moved = text.replacen("    on: dish\n", "    on: pan\n", 1);
    assert_ne!(moved, text, "the kitchen's croissant starts on the dish");
    let scene = dir.path().join("moved.scene.yaml");
    std::fs::write(&scene, moved).unwrap();
    let _server = Killed(planner(
        dir.path(),
        "serve",
        &["sim", "serve", scene.to_str().unwrap(), "--lockstep"],
    ));
    let robot = crate::ros2_robot::patient_robot_yaml(dir.path());
    let args =
        ["run", "domains/kitchen/heat_croissant.pddl", "--robot", "ros2", "--robot-config", &robot];
    let mut run = planner(dir.path(), "run", &args);
    let status = crate::signals::wait_at_most(&mut run, 120);
    let stdout = std::fs::read_to_string(dir.path().join("run.out")).unwrap();
    let stderr = std::fs::read_to_string(dir.path().join("run.err")).unwrap();
    assert_eq!(status.code(), Some(41), "{stdout}\n{stderr}");
    assert!(stderr.contains("the world does not match the problem"), "{stderr}");
    assert!(stderr.contains("(in croissant pan)"), "{stderr}");
    assert!(!stdout.contains("execution:"), "an action started: {stdout}");
}
