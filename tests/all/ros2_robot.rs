//! `planner run --robot ros2` against `planner sim serve`, two processes over DDS, and the robot's
//! faults: a pose in another frame, a NaN pose, a server killed mid-run. Each test re-runs itself
//! inside a private network namespace it makes (`unshare -n`, `lo` up with multicast and a
//! `224.0.0.0/4` route), so no packet leaves the machine; where namespaces cannot be made it fails
//! under `CI=true` and elsewhere says why and skips. Every child process is killed on a deadline and when the test ends, so nothing
//! hangs or outlives the test. The test process itself joins the DDS domain to watch the twists
//! the run sends (the arm must be told to stop) and to play a faulty driver.

#![allow(clippy::unwrap_used)] // test helpers unwrap like the tests they serve

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

use planner_ros2::dds::{Node, Publication, Subscription};
use planner_ros2::msg::builtin_interfaces::Time;
use planner_ros2::msg::geometry_msgs::{Point, Pose, PoseStamped, TwistStamped};
use planner_ros2::msg::std_msgs::Header;

const PLANNER: &str = env!("CARGO_BIN_EXE_planner");
const PROBLEM: &str = "domains/kitchen/heat_croissant.pddl";
const SCENE: &str = "domains/kitchen/scene.yaml";
const TWIST: &str = "/servo_node/delta_twist_cmds";
/// No test's process runs longer than this.
const DEADLINE: Duration = Duration::from_secs(120);

/// True inside the namespace (do the work); outside, re-runs test `module::name` in a new one
/// and asserts that it passed, then returns false (the shared rule: `tests/support/environment.rs`).
pub(crate) fn in_private_network(module: &str, name: &str) -> bool {
    crate::environment::in_private_network(&format!("{module}::{name}"))
}

/// A robot.yaml of the defaults with a 5 s `lost_timeout` and a 1 s `max_pose_age`: a test
/// machine under load must not lose a publisher that is only slow, nor find a topic that arrives
/// a few periods late stale (the kill test then waits 5 s for the loss).
pub(crate) fn patient_robot_yaml(dir: &Path) -> String {
    let path = dir.join("robot.yaml");
    std::fs::write(&path, "lost_timeout: 5\nmax_pose_age: 1\n").unwrap();
    path.to_str().unwrap().to_string()
}

/// A child process killed when dropped; its output goes to files (a pipe could fill and block it).
struct Process {
    child: Child,
    out: PathBuf,
    err: PathBuf,
}

impl Process {
    fn start(dir: &Path, name: &str, args: &[&str]) -> Self {
        let out = dir.join(format!("{name}.out"));
        let err = dir.join(format!("{name}.err"));
        let child = Command::new(PLANNER)
            .args(args)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .stdin(Stdio::null())
            .stdout(std::fs::File::create(&out).unwrap())
            .stderr(std::fs::File::create(&err).unwrap())
            .spawn()
            .unwrap();
        Self { child, out, err }
    }

    /// Its exit status, or a panic (after killing it) past the deadline; `watch` runs meanwhile.
    fn wait(&mut self, started: Instant, mut watch: impl FnMut()) -> ExitStatus {
        loop {
            if let Some(status) = self.child.try_wait().unwrap() {
                watch();
                return status;
            }
            if started.elapsed() > DEADLINE {
                let _ = self.child.kill();
                panic!("still running after {DEADLINE:?}: {}", self.stderr());
            }
            watch();
            std::thread::sleep(Duration::from_millis(5));
        }
    }

    fn stdout(&self) -> String {
        std::fs::read_to_string(&self.out).unwrap()
    }

    fn stderr(&self) -> String {
        std::fs::read_to_string(&self.err).unwrap()
    }
}

impl Drop for Process {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// The twists the run sends, as the arm would receive them.
struct ArmWatch {
    twists: Subscription<TwistStamped>,
    received: Vec<TwistStamped>,
    _node: Node,
}

impl ArmWatch {
    fn new(node: Node) -> Self {
        Self { twists: node.subscription(TWIST).unwrap(), received: Vec::new(), _node: node }
    }

    fn take(&mut self) {
        while let Some(t) = self.twists.take().unwrap() {
            self.received.push(t);
        }
    }

    /// After the run ended: its last twist was zero, and some twist came before it.
    fn assert_told_to_stop(&mut self) {
        // The last datagrams may still be in flight when the process has exited.
        let until = Instant::now() + Duration::from_secs(1);
        while Instant::now() < until {
            self.take();
            std::thread::sleep(Duration::from_millis(10));
        }
        let last = self.received.last().expect("the arm received twists");
        let v = &last.twist.linear;
        assert_eq!([v.x, v.y, v.z], [0.0; 3], "the last of {} twists moves", self.received.len());
    }
}

/// miette's report as one line: its wrapping and box drawing taken out.
pub(crate) fn one_line(report: &str) -> String {
    let words = report.split_whitespace().filter(|w| !["│", "×", "╰─▶", "├─▶"].contains(w));
    words.collect::<Vec<_>>().join(" ")
}

/// The channels of an MCAP file.
fn channels(path: &Path) -> BTreeSet<String> {
    let bytes = std::fs::read(path).unwrap();
    mcap::MessageStream::new(&bytes).unwrap().map(|m| m.unwrap().channel.topic.clone()).collect()
}

fn report(process: &Process) -> serde_json::Value {
    serde_json::from_str(&process.stdout()).unwrap_or_else(|e| {
        panic!("not a JSON report ({e}): {}\n{}", process.stdout(), process.stderr())
    })
}

#[test]
fn the_kitchen_reaches_its_goal_over_ros2_with_the_simulators_plan_and_channels() {
    if !in_private_network(
        "ros2_robot",
        "the_kitchen_reaches_its_goal_over_ros2_with_the_simulators_plan_and_channels",
    ) {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let started = Instant::now();
    let mut watch = ArmWatch::new(Node::new(0).unwrap());
    // Nothing publishes the button's `pressed` (the kitchen's predicates never read it): the
    // server leaves the topic out and the run must not wait for it.
    let patient = dir.path().join("robot.yaml");
    let yaml = "lost_timeout: 5\nmax_pose_age: 1\nattributes:\n  button: {pressed: none}\n";
    std::fs::write(&patient, yaml).unwrap();
    let patient = patient.to_str().unwrap();
    let serve = ["sim", "serve", SCENE, "--lockstep", "--robot-config", patient];
    let _server = Process::start(dir.path(), "serve", &serve);
    let ros_mcap = dir.path().join("ros2.mcap");
    let sim_mcap = dir.path().join("sim.mcap");
    let ros_record = ros_mcap.to_str().unwrap();
    let mut run = Process::start(
        dir.path(),
        "run",
        &[
            "run",
            PROBLEM,
            "--robot",
            "ros2",
            "--json",
            "--record",
            ros_record,
            "--robot-config",
            patient,
        ],
    );
    let status = run.wait(started, || watch.take());
    assert!(status.success(), "{status}: {}", run.stderr());
    let ros = report(&run);
    assert_eq!(ros["goal_reached"], true, "{}", ros["end_reason"]);

    let sim_record = sim_mcap.to_str().unwrap();
    let mut sim =
        Process::start(dir.path(), "sim", &["run", PROBLEM, "--json", "--record", sim_record]);
    assert!(sim.wait(started, || {}).success(), "{}", sim.stderr());
    let sim = report(&sim);
    assert_eq!(ros["initial_plan"], sim["initial_plan"], "the same plan as in the simulator");
    assert_eq!(channels(&ros_mcap), channels(&sim_mcap));
    watch.assert_told_to_stop();
}

/// The physics world over ROS 2: `planner sim serve --robot mujoco` serves the kitchen in MuJoCo,
/// with what the gripper holds on `/gripper/held` from its fingers' own signals (stalled on one
/// body), and `planner run --robot ros2` heats the croissant through that interface alone.
#[cfg(feature = "mujoco")]
#[test]
fn the_kitchen_reaches_its_goal_over_ros2_against_the_mujoco_world() {
    if !in_private_network(
        "ros2_robot",
        "the_kitchen_reaches_its_goal_over_ros2_against_the_mujoco_world",
    ) {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let started = Instant::now();
    let config = dir.path().join("robot.yaml");
    let yaml = "lost_timeout: 5\nmax_pose_age: 1\nheld: /gripper/held\nattributes:\n  button: {pressed: none}\n";
    std::fs::write(&config, yaml).unwrap();
    let config = config.to_str().unwrap();
    let serve = ["sim", "serve", SCENE, "--lockstep", "--robot", "mujoco", "--seed", "2"];
    let server =
        Process::start(dir.path(), "serve", &[&serve[..], &["--robot-config", config]].concat());
    let mut run = Process::start(
        dir.path(),
        "run",
        &["run", PROBLEM, "--robot", "ros2", "--json", "--seed", "2", "--robot-config", config],
    );
    let status = run.wait(started, || {});
    assert!(status.success(), "{status}: {}", run.stderr());
    let report = report(&run);
    assert_eq!(report["goal_reached"], true, "{}", report["end_reason"]);
    assert!(server.stderr().contains("in MuJoCo over ROS 2"), "{}", server.stderr());
}

/// A second driver publishing `/croissant/pose` as `pose` gives, while the served kitchen runs.
fn faulty_driver(name: &str, pose: PoseStamped, expected: &str) {
    if !in_private_network("ros2_robot", name) {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let started = Instant::now();
    let node = Node::new(0).unwrap();
    let faulty: Publication<PoseStamped> = node.publication("/croissant/pose").unwrap();
    let mut watch = ArmWatch::new(node);
    let _server = Process::start(dir.path(), "serve", &["sim", "serve", SCENE, "--lockstep"]);
    let patient = patient_robot_yaml(dir.path());
    let args = ["run", PROBLEM, "--robot", "ros2", "--robot-config", &patient];
    let mut run = Process::start(dir.path(), "run", &args);
    let mut last = Instant::now();
    let status = run.wait(started, || {
        watch.take();
        if last.elapsed() > Duration::from_millis(20) {
            faulty.publish(pose.clone()).unwrap();
            last = Instant::now();
        }
    });
    let stderr = one_line(&run.stderr());
    assert_eq!(status.code(), Some(40), "{stderr}");
    assert!(stderr.contains(expected), "{stderr}");
    watch.assert_told_to_stop();
}

fn croissant_pose(frame: &str, x: f64) -> PoseStamped {
    PoseStamped {
        header: Header { stamp: Time::from_seconds(0.0), frame_id: frame.into() },
        pose: Pose { position: Point { x, y: -0.3, z: 0.03 }, ..Pose::default() },
    }
}

#[test]
fn a_pose_in_another_frame_ends_the_run_with_40_and_the_arm_stopped() {
    faulty_driver(
        "a_pose_in_another_frame_ends_the_run_with_40_and_the_arm_stopped",
        croissant_pose("map", 0.65),
        "frame id `map`, expected `base_link`",
    );
}

#[test]
fn a_nan_pose_ends_the_run_with_40_and_the_arm_stopped() {
    faulty_driver(
        "a_nan_pose_ends_the_run_with_40_and_the_arm_stopped",
        croissant_pose("base_link", f64::NAN),
        "a pose that is not finite",
    );
}

#[test]
fn a_server_killed_mid_run_ends_the_run_with_40_and_the_arm_stopped() {
    if !in_private_network(
        "ros2_robot",
        "a_server_killed_mid_run_ends_the_run_with_40_and_the_arm_stopped",
    ) {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let started = Instant::now();
    let mut watch = ArmWatch::new(Node::new(0).unwrap());
    // In real time, so that the run is still going when the server dies.
    let mut server = Process::start(dir.path(), "serve", &["sim", "serve", SCENE]);
    let patient = patient_robot_yaml(dir.path());
    let args = ["run", PROBLEM, "--robot", "ros2", "--robot-config", &patient];
    let mut run = Process::start(dir.path(), "run", &args);
    let mut killed = false;
    let status = run.wait(started, || {
        watch.take();
        // Half a second of commands into the run, the driver dies.
        if !killed && watch.received.len() > 25 {
            server.child.kill().unwrap();
            killed = true;
        }
    });
    assert!(killed, "the run ended before the server was killed: {}", run.stderr());
    let stderr = one_line(&run.stderr());
    assert_eq!(status.code(), Some(40), "{stderr}");
    assert!(stderr.contains("stopped answering"), "{stderr}");
    assert!(stderr.contains("/end_effector/pose"), "{stderr}");
    watch.assert_told_to_stop();
}

/// An arm that never steps (a lockstep server listening for twists on another topic: a lost
/// command, a driver repeating a frozen pose, a pose that stops arriving) neither hangs the run
/// nor passes for a live one, nor is driven blind: the run sends its commands again every
/// period while it waits, the moving twist only once more (a period late) and zero from two
/// periods on, then ends with 40 after `lost_timeout` (5 s here), the arm told to stop.
#[test]
fn an_arm_whose_pose_stops_gets_zero_twists_from_two_periods_on_then_the_run_ends_with_40() {
    if !in_private_network(
        "ros2_robot",
        "an_arm_whose_pose_stops_gets_zero_twists_from_two_periods_on_then_the_run_ends_with_40",
    ) {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let started = Instant::now();
    let mut watch = ArmWatch::new(Node::new(0).unwrap());
    let deaf = dir.path().join("deaf.yaml");
    std::fs::write(&deaf, "twist_topic: /nobody/listens\n").unwrap();
    let deaf = deaf.to_str().unwrap();
    let serve = ["sim", "serve", SCENE, "--lockstep", "--robot-config", deaf];
    let _server = Process::start(dir.path(), "serve", &serve);
    let patient = patient_robot_yaml(dir.path());
    let args = ["run", PROBLEM, "--robot", "ros2", "--robot-config", &patient];
    let mut run = Process::start(dir.path(), "run", &args);
    let status = run.wait(started, || watch.take());
    let stderr = one_line(&run.stderr());
    assert_eq!(status.code(), Some(40), "{stderr}");
    assert!(stderr.contains("none a period on for lost_timeout, 5 s"), "{stderr}");
    watch.assert_told_to_stop();
    // One state answered again and again: about 250 periods in 5 s, however slow the machine.
    let stamps: BTreeSet<_> =
        watch.received.iter().map(|t| (t.header.stamp.sec, t.header.stamp.nanosec)).collect();
    assert_eq!(stamps.len(), 1, "{stamps:?}");
    assert!(watch.received.len() > 10, "{} twists", watch.received.len());
    // The servo watchdog: after the last pose, the command and one repeat of it move the arm
    // (before: every one of ~250 twists moved it, ~0.5 m at the speed limit in 1 s).
    let moving =
        |t: &TwistStamped| [t.twist.linear.x, t.twist.linear.y, t.twist.linear.z] != [0.0; 3];
    let moves: Vec<usize> =
        watch.received.iter().enumerate().filter(|(_, t)| moving(t)).map(|(i, _)| i).collect();
    assert!(!moves.is_empty(), "the first command moves the arm");
    assert!(moves.len() <= 2 && moves.iter().all(|&i| i < 2), "moving twists at {moves:?}");
}

/// `learn --robot-config` refuses what `run --robot-config` refuses (one validation path),
/// whatever the demos are.
#[test]
fn learn_refuses_the_robot_yaml_run_refuses() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("robot.yaml");
    std::fs::write(&path, "connect_timeout: -1\n").unwrap();
    let out = Command::new(PLANNER)
        .args(["learn", "--demos", "domains/kitchen/demos/grasp/grasp-0.mcap", "--robot-config"])
        .arg(&path)
        .arg("-o")
        .arg(dir.path().join("s.json"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    let stderr = one_line(&String::from_utf8_lossy(&out.stderr));
    assert_eq!(out.status.code(), Some(31), "{stderr}");
    assert!(
        stderr.contains("robot.yaml:1:1: connect_timeout: -1, expected a positive"),
        "{stderr}"
    );
    assert!(!dir.path().join("s.json").exists());
}

/// robot.yaml errors exit 31 at their file, line and column before anything joins DDS; flags
/// the ROS 2 robot cannot honour exit 36.
#[test]
fn robot_yaml_errors_and_simulator_only_flags_are_refused_before_connecting() {
    let dir = tempfile::tempdir().unwrap();
    let long = format!("twist_topic: /{}\n", "a".repeat(300));
    let cases = [
        (
            "objects:\n  croissant:\n    type: geometry_msgs/msg/PointStamped\n",
            "3:11",
            "unknown variant",
        ),
        ("objects:\n  bagel: {type: tf2_msgs/msg/TFMessage}\n", "2:3", "`bagel` is not an object"),
        ("twist_topic: /servo node\n", "1:14", "is not a ROS 2 topic name"),
        ("attributes:\n  croissant:\n    lit: /croissant/lit\n", "3:5", "no attribute `lit`"),
        ("lost_timeout: -1\n", "1:1", "expected a positive number"),
        // A YAML null is no topic (it was read as the relative topic `null`), at its place.
        ("attributes:\n  button:\n    pressed: null\n", "3:14", "expected a ROS 2 topic name"),
        ("attributes:\n  button:\n    pressed: 7\n", "3:14", "expected a ROS 2 topic name"),
        // Longer than rmw's 247 characters: refused here, not left to break discovery.
        (long.as_str(), "1:14", "longer than ROS 2 allows (247"),
        ("gripper:\n  closed: 1.0e9\n", "2:3", "closed 1000000000, expected a joint position"),
        ("gripper:\n  open: -1.0e308\n", "2:3", "expected a joint position within ±1000"),
        ("colour: red\n", "1:1", "unknown field `colour`"),
        (
            "objects:\n  pan: {type: geometry_msgs/msg/PoseStamped, topic: /croissant/pose}\n",
            "",
            "both",
        ),
    ];
    for (i, (text, place, expected)) in cases.iter().enumerate() {
        let path = dir.path().join(format!("robot{i}.yaml"));
        std::fs::write(&path, text).unwrap();
        let out = Command::new(PLANNER)
            .args(["run", PROBLEM, "--robot", "ros2", "--robot-config"])
            .arg(&path)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .unwrap();
        let stderr = one_line(&String::from_utf8_lossy(&out.stderr));
        assert_eq!(out.status.code(), Some(31), "{text}: {stderr}");
        let at = format!("robot{i}.yaml:{place}");
        assert!(stderr.contains(&at) && stderr.contains(expected), "{text}: {stderr}");
    }
    let out = Command::new(PLANNER)
        .args(["run", PROBLEM, "--robot", "ros2", "--perturb", "croissant-and-pan-moved"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(36), "{}", String::from_utf8_lossy(&out.stderr));
}
