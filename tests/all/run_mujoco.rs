//! `planner run --robot mujoco` and `planner experiment --robot mujoco`: the kitchen in the MuJoCo physics world, where the croissant
//! stays in the hand only by the fingers' friction (a build with the `mujoco` feature); without
//! the feature the flag is refused with how to build it.

use assert_cmd::Command;

fn planner() -> Command {
    Command::cargo_bin("planner").expect("the planner binary is built by cargo test")
}

/// The shipped grasp skill, learned in the kinematic simulator, grasps the croissant in the dish
/// with the physical gripper on every seed tried, and the run records as any other.
#[cfg(feature = "mujoco")]
#[test]
fn the_shipped_grasp_holds_the_croissant_in_mujoco_and_the_run_records() {
    let dir = tempfile::tempdir().expect("temp dir");
    for seed in 1..=3 {
        let record = dir.path().join(format!("grasp-{seed}.mcap"));
        let out = planner()
            .args(["run", "domains/kitchen/grasp_croissant.pddl", "--robot", "mujoco", "--json"])
            .args(["--seed", &seed.to_string(), "--record"])
            .arg(&record)
            .output()
            .expect("run");
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert_eq!(
            out.status.code(),
            Some(0),
            "seed {seed}: {stdout}{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let report: serde_json::Value = serde_json::from_str(&stdout).expect("a JSON report");
        assert_eq!(report["goal_reached"], true, "seed {seed}");
        assert_eq!(report["replans"].as_array().map(Vec::len), Some(0), "seed {seed}: {stdout}");
        assert!(std::fs::metadata(&record).expect("recorded").len() > 1000);
    }
}

#[cfg(not(feature = "mujoco"))]
#[test]
fn without_the_feature_robot_mujoco_exits_36_and_says_how_to_build_it() {
    let out = planner()
        .args(["run", "domains/kitchen/grasp_croissant.pddl", "--robot", "mujoco"])
        .output()
        .expect("run");
    assert_eq!(out.status.code(), Some(36));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("`mujoco` feature") && stderr.contains("install-mujoco.sh"),
        "{stderr}"
    );
    assert!(!stderr.contains("relearning"), "said before any skill is learned: {stderr}");
}

/// `planner experiment --robot mujoco` runs its seeds in parallel, each in its own MuJoCo world.
#[cfg(feature = "mujoco")]
#[test]
fn an_experiment_in_mujoco_runs_every_seed_in_its_own_physics_world() {
    let out = planner()
        .args(["experiment", "domains/kitchen/grasp_croissant.pddl", "--robot", "mujoco"])
        .args(["--runs", "3", "--seed", "4", "--json"])
        .output()
        .expect("experiment");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}{}", String::from_utf8_lossy(&out.stderr));
    let summaries: serde_json::Value = serde_json::from_str(&stdout).expect("JSON summaries");
    assert_eq!(summaries[0]["successes"], 3, "{stdout}");
}

#[test]
fn an_experiment_refuses_a_ros2_robot_with_exit_36() {
    let out = planner()
        .args(["experiment", "domains/kitchen/grasp_croissant.pddl", "--robot", "ros2"])
        .output()
        .expect("experiment");
    assert_eq!(out.status.code(), Some(36));
    assert!(String::from_utf8_lossy(&out.stderr).contains("drives one arm"));
}

/// `planner demo --robot mujoco`: the teacher's grasp performed by the physical gripper is kept
/// and recorded from MuJoCo (the croissant held at the end by the fingers' own signals); the
/// press taught with the gripper open (as the kitchen's was before it was taught closed) never
/// presses the button with the real pads, so every attempt is discarded and the command exits
/// 1 with nothing written.
#[cfg(feature = "mujoco")]
#[test]
fn demos_taught_in_mujoco_are_kept_only_when_they_did_what_they_did_in_the_simulator() {
    let dir = tempfile::tempdir().expect("temp dir");
    let grasps = dir.path().join("grasp");
    let out = planner()
        .args(["demo", "grasp", "--scene", "domains/kitchen/scene.yaml", "-n", "1", "--seed", "2"])
        .args(["--robot", "mujoco", "-o"])
        .arg(&grasps)
        .output()
        .expect("demo");
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let demo = skills::Demonstration::read_mcap(grasps.join("grasp-0.mcap")).expect("a demo");
    let last = demo.samples.last().expect("samples");
    assert_eq!(last.states["grasped"], "true", "held by friction at the end");
    let food = last.objects["croissant"];
    assert!(food.z > 0.05, "lifted off the dish: {food:?}");
    assert!((food - last.end_effector).xy().norm() < 0.03, "between the pads: {food:?}");

    let open_handed = dir.path().join("press.teach.yaml");
    let taught = std::fs::read_to_string("domains/kitchen/demos/press/teach.yaml").expect("read");
    assert!(taught.contains("gripper: closed"), "the shipped press is taught closed");
    std::fs::write(&open_handed, taught.replace("gripper: closed", "gripper: open"))
        .expect("write");
    let presses = dir.path().join("press");
    let out = planner()
        .args(["demo", "press", "--scene", "domains/kitchen/scene.yaml", "-n", "1", "--seed", "1"])
        .arg("--teach")
        .arg(&open_handed)
        .args(["--robot", "mujoco", "-o"])
        .arg(&presses)
        .output()
        .expect("demo");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert_eq!(stderr.matches("discarded the demonstration").count(), 3, "{stderr}");
    assert!(stderr.contains("stove4 ended off"), "{stderr}");
    assert!(std::fs::read_dir(&presses).map_or(true, |d| d.count() == 0), "nothing written");
    // The kitchen's own press, taught with closed fingers, presses the physical button.
    let out = planner()
        .args(["demo", "press", "--domain", "domains/kitchen", "-n", "2", "--seed", "1"])
        .args(["--robot", "mujoco", "-o"])
        .arg(&presses)
        .output()
        .expect("demo");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    assert!(!stderr.contains("discarded"), "{stderr}");
    assert!(presses.join("press-1.mcap").is_file());
}

#[cfg(not(feature = "mujoco"))]
#[test]
fn without_the_feature_eval_step_robot_mujoco_exits_36_before_learning() {
    let out = planner()
        .args(["skill", "eval-step", "domains/kitchen/grasp_croissant.pddl"])
        .args(["(grasp croissant dish)", "--robot", "mujoco"])
        .output()
        .expect("eval-step");
    assert_eq!(out.status.code(), Some(36));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("`mujoco` feature") && !stderr.contains("relearning"), "{stderr}");
}

#[cfg(not(feature = "mujoco"))]
#[test]
fn without_the_feature_demo_robot_mujoco_exits_36() {
    let dir = tempfile::tempdir().expect("temp dir");
    let out = planner()
        .args(["demo", "grasp", "--scene", "domains/kitchen/scene.yaml", "-n", "1"])
        .args(["--robot", "mujoco", "-o"])
        .arg(dir.path())
        .output()
        .expect("demo");
    assert_eq!(out.status.code(), Some(36));
    assert!(String::from_utf8_lossy(&out.stderr).contains("`mujoco` feature"));
}

/// `planner skill eval-step --robot mujoco`: each attempt in MuJoCo, arranged like the
/// simulator's drawn start. The shipped grasp holds the croissant from every start tried; maze
/// 1's set-left, taught with the kinematic sphere, pushes the cylinder off its line with the
/// physical fingers, so the same attempts that succeed in the simulator stall there.
#[cfg(feature = "mujoco")]
#[test]
fn eval_step_runs_its_attempts_in_mujoco() {
    let successes = |problem: &str, step: &str, robot: &str| {
        let out = planner()
            .args(["skill", "eval-step", problem, step, "--robot", robot])
            .args(["--starts", "3", "--seed", "0", "--json"])
            .output()
            .expect("eval-step");
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert_eq!(out.status.code(), Some(0), "{stdout}{}", String::from_utf8_lossy(&out.stderr));
        let report: serde_json::Value = serde_json::from_str(&stdout).expect("a JSON report");
        report["successes"].as_u64().expect("a count")
    };
    let grasp = ("domains/kitchen/grasp_croissant.pddl", "(grasp croissant dish)");
    assert_eq!(successes(grasp.0, grasp.1, "mujoco"), 3);
    let set_left = ("domains/maze/maze1.pddl", "(set-left cylinder)");
    assert_eq!(successes(set_left.0, set_left.1, "sim"), 3);
    assert_eq!(successes(set_left.0, set_left.1, "mujoco"), 0, "the physical fingers' contact");
}
