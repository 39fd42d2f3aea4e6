//! The ROS 2 loop's latency over loopback DDS (rustdds), a benchmark, not a test:
//!
//! 1. pose published -> twist received: one participant plays the arm (publishes a
//!    `PoseStamped` every 20 ms control period), another the controller (takes the pose, answers
//!    with a `TwistStamped` of the same stamp, polling as `Ros2Robot` does); the arm times each
//!    round trip. Median and p99 against the 20 ms period.
//! 2. control cycles per second sustained: `planner sim serve --lockstep`'s server and a
//!    `Ros2Robot` on the kitchen's full topic map (8 object poses, 6 attributes, the gripper),
//!    the robot observing, commanding and advancing as fast as the server answers.
//!
//! DDS discovery multicasts: run it in a private network namespace, as `bench/ros2/run.sh` does.
//! With the argument `peer` it runs the benchmark against the independent CycloneDDS arm instead
//! (`support/peer_latency.rs`, `bench/ros2/peer.sh`).

#[path = "../tests/fake_robot_scene.rs"]
mod fake_robot_scene;
#[path = "support/peer_latency.rs"]
mod peer_latency;

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use executor::{Robot, snapshot::Snapshot};
use planner_ros2::dds::Node;
use planner_ros2::msg::builtin_interfaces::Time;
use planner_ros2::msg::geometry_msgs::{PoseStamped, TwistStamped};
use planner_ros2::{Ros2Robot, SimServer, robot_config::RobotFile, serve::Pacing};

const ROUNDS: usize = 1000;
const PERIOD: Duration = Duration::from_millis(20);
const POLL: Duration = Duration::from_micros(200);

fn percentile(sorted: &[f64], p: f64) -> f64 {
    let i = ((sorted.len() as f64 - 1.0) * p).round() as usize;
    sorted[i.min(sorted.len() - 1)]
}

fn round_trips() -> Result<Vec<f64>, Box<dyn std::error::Error>> {
    let stop = Arc::new(AtomicBool::new(false));
    let controller_stop = stop.clone();
    let controller = std::thread::spawn(move || -> Result<(), planner_ros2::dds::DdsError> {
        let node = Node::new(0)?;
        let mut poses = node.subscription::<PoseStamped>("/end_effector/pose")?;
        let twists = node.publication::<TwistStamped>("/servo_node/delta_twist_cmds")?;
        while !controller_stop.load(Ordering::Relaxed) {
            while let Some(p) = poses.take()? {
                twists.publish(TwistStamped { header: p.header, ..TwistStamped::default() })?;
            }
            std::thread::sleep(POLL);
        }
        Ok(())
    });
    let node = Node::new(0)?;
    let poses = node.publication::<PoseStamped>("/end_effector/pose")?;
    let mut twists = node.subscription::<TwistStamped>("/servo_node/delta_twist_cmds")?;
    let mut times = Vec::new();
    let mut round = 0u32;
    // Discovery first: rounds start once one answer has come back.
    let warmup = Instant::now() + Duration::from_secs(30);
    let mut answered = false;
    while !answered && Instant::now() < warmup {
        let mut p = PoseStamped::default();
        p.header.stamp = Time { sec: -1, nanosec: 0 };
        poses.publish(p)?;
        std::thread::sleep(Duration::from_millis(50));
        answered = twists.take()?.is_some();
    }
    while twists.take()?.is_some() {}
    while times.len() < ROUNDS && answered {
        round += 1;
        let mut p = PoseStamped::default();
        p.header.stamp = Time { sec: 0, nanosec: round };
        let sent = Instant::now();
        poses.publish(p)?;
        loop {
            match twists.take()? {
                Some(t) if t.header.stamp.nanosec == round => break,
                Some(_) => {}
                None if sent.elapsed() > Duration::from_secs(1) => break,
                None => std::hint::spin_loop(),
            }
        }
        times.push(sent.elapsed().as_secs_f64() * 1e3);
        std::thread::sleep(PERIOD.saturating_sub(sent.elapsed()));
    }
    stop.store(true, Ordering::Relaxed);
    let _ = controller.join();
    Ok(times)
}

fn cycles_per_second() -> Result<(f64, u64), Box<dyn std::error::Error>> {
    let scene = sim::Scene::from_yaml_file("domains/kitchen/scene.yaml")
        .or_else(|_| sim::Scene::from_yaml_file("../domains/kitchen/scene.yaml"))?;
    let world = scene.description();
    let map = RobotFile::defaults().resolve(&world)?;
    let stop = Arc::new(AtomicBool::new(false));
    let server_stop = stop.clone();
    let (server_scene, server_map) = (scene.clone(), map.clone());
    let server = std::thread::spawn(move || {
        let mut server = SimServer::new(&server_scene, server_map, 0).map_err(|e| e.to_string())?;
        server.run(Pacing::Lockstep, 1e9, &server_stop).map_err(|e| e.to_string())
    });
    let mut robot = Ros2Robot::connect(map, &world)?;
    let mut snapshot = Snapshot::empty();
    robot.observe(&mut snapshot)?;
    let mut perturbed = Vec::new();
    let started = Instant::now();
    let mut cycles = 0u64;
    while started.elapsed() < Duration::from_secs(10) {
        robot.observe(&mut snapshot)?;
        robot.move_end_effector(nalgebra::Vector3::zeros())?;
        robot.drive_gripper(100.0)?;
        robot.advance(&mut perturbed)?;
        cycles += 1;
    }
    let rate = cycles as f64 / started.elapsed().as_secs_f64();
    stop.store(true, Ordering::Relaxed);
    let steps = server.join().map_err(|_| "the server panicked")??;
    Ok((rate, steps))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    if std::env::args().any(|a| a == "peer") {
        return peer_latency::main();
    }
    let mut times = round_trips()?;
    if times.is_empty() {
        return Err("no twist came back: is multicast on lo (bench/ros2/run.sh)?".into());
    }
    times.sort_by(f64::total_cmp);
    println!(
        "pose -> twist over loopback DDS, {} rounds at a 20 ms period: median {:.3} ms, p99 {:.3} ms, max {:.3} ms ({:.1}% / {:.1}% of the period)",
        times.len(),
        percentile(&times, 0.5),
        percentile(&times, 0.99),
        times[times.len() - 1],
        percentile(&times, 0.5) / 20.0 * 100.0,
        percentile(&times, 0.99) / 20.0 * 100.0,
    );
    let (rate, steps) = cycles_per_second()?;
    println!(
        "sustained control cycles, Ros2Robot against the lockstep SimServer (kitchen topic map): {rate:.0} cycles/s ({steps} server steps; 50/s needed)"
    );
    Ok(())
}
