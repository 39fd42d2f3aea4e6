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
