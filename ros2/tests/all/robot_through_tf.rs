//! The robot reading an arm that publishes everything as TF, in process: `base_link -> table` on
//! `/tf_static` (published once, transient-local, before the robot joins), `table -> world` and
//! `world -> <object>` on `/tf`, and the end-effector `base_link -> tool0`. The robot holds the
//! end-effector's orientation (a drifted wrist gets the angular twist back), and a dynamic link
//! that stops makes every pose behind it stale, by the link's name. No timing is asserted:
//! the loops only bound how long they wait. In a private network namespace, as every DDS test.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::thread::JoinHandle;
use std::time::Duration;

use executor::{Robot, robot::RobotError, snapshot::Snapshot};
use nalgebra::{Isometry3, Vector3};
use planner_ros2::dds::{Node, Publication};
use planner_ros2::msg::builtin_interfaces::Time;
use planner_ros2::msg::geometry_msgs::{TransformStamped, TwistStamped};
use planner_ros2::msg::sensor_msgs::JointState;
use planner_ros2::msg::std_msgs::Header;
use planner_ros2::msg::tf2_msgs::TFMessage;
use planner_ros2::qos::{Qos, Role};
use planner_ros2::tf_tree::transform_stamped;
use planner_ros2::{RobotConfig, Ros2Robot};

fn kitchen() -> world::WorldDescription {
    sim::Scene::from_yaml_file("../domains/kitchen/scene.yaml").expect("the kitchen").description()
}

/// What the arm does once the robot has connected.
#[derive(Clone, Copy, PartialEq)]
enum Then {
    /// The wrist turns 0.2 rad about z.
    Drifts,
    /// `table -> world` is published no more.
    FreezesTheWorld,
}

fn link(parent: &str, child: &str, stamp: f64, at: [f64; 3], yaw: f64) -> TransformStamped {
    let t = Isometry3::new(Vector3::from(at), Vector3::z() * yaw);
    transform_stamped(parent, child, stamp, &t)
}

/// The arm, publishing every 20 ms (its stamps 20 ms on each time) until dropped.
struct Arm {
    connected: Arc<AtomicBool>,
    stop: Arc<AtomicBool>,
    thread: Option<JoinHandle<()>>,
}

impl Arm {
    fn start(then: Then) -> Self {
        let connected = Arc::new(AtomicBool::new(false));
        let stop = Arc::new(AtomicBool::new(false));
        let (after, stopping) = (connected.clone(), stop.clone());
        let thread = std::thread::spawn(move || {
            let node = Node::new(0).expect("a participant");
            let static_qos = Qos::default_for(Role::StaticTf);
            let statics: Publication<TFMessage> =
                node.publication_with("/tf_static", Some(&static_qos)).expect("a writer");
            let tf: Publication<TFMessage> = node.publication("/tf").expect("a writer");
            let joints: Publication<JointState> =
                node.publication("/joint_states").expect("a writer");
            let table = link("base_link", "table", 0.0, [0.5, 0.0, 0.0], 0.0);
            statics.publish(TFMessage { transforms: vec![table] }).expect("published");
            let objects: Vec<String> = kitchen().objects.iter().map(|o| o.name.clone()).collect();
            let mut stamp = 0.0;
            while !stopping.load(Ordering::Relaxed) {
                let later = after.load(Ordering::Relaxed);
                let yaw = if later && then == Then::Drifts { 0.2 } else { 0.0 };
                let mut transforms = vec![link("base_link", "tool0", stamp, [0.3, 0.0, 0.4], yaw)];
                if !(later && then == Then::FreezesTheWorld) {
                    transforms.push(link("table", "world", stamp, [0.0, 0.1, 0.0], 0.0));
                }
                for (i, name) in objects.iter().enumerate() {
                    let at = [0.1 * i as f64, 0.0, 0.0];
                    transforms.push(link("world", name, stamp, at, 0.0));
                }
                tf.publish(TFMessage { transforms }).expect("published");
                let header = Header { stamp: Time::from_seconds(stamp), frame_id: String::new() };
                let state = JointState {
                    header,
                    name: vec!["gripper_joint".into()],
                    position: vec![0.04],
                    ..JointState::default()
                };
                joints.publish(state).expect("published");
                stamp += 0.02;
                std::thread::sleep(Duration::from_millis(20));
            }
        });
        Self { connected, stop, thread: Some(thread) }
    }
}

impl Drop for Arm {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}

/// A robot of the arm above: every pose from TF, no attribute published.
fn robot(max_pose_age: f64) -> Ros2Robot {
    let world = kitchen();
    let mut yaml = format!(
        "max_pose_age: {max_pose_age}\nlost_timeout: 5\nconnect_timeout: 30\n\
         poses: tf2_msgs/msg/TFMessage\n\
         end_effector: {{type: tf2_msgs/msg/TFMessage, child_frame_id: tool0}}\nattributes:\n"
    );
    for o in world.objects.iter().filter(|o| !o.attributes.is_empty()) {
        let none: Vec<String> = o.attributes.iter().map(|(a, _)| format!("{a}: none")).collect();
        yaml += &format!("  {}: {{{}}}\n", o.name, none.join(", "));
    }
    let file = RobotConfig::from_yaml(&yaml, "robot.yaml".as_ref()).expect("valid");
    Ros2Robot::connect(file.resolve(&world).expect("resolves"), &world).expect("joins DDS")
}

/// One control cycle that commands no motion.
fn cycle(robot: &mut Ros2Robot, snapshot: &mut Snapshot) -> Result<(), RobotError> {
    robot.observe(snapshot)?;
    robot.move_end_effector(Vector3::zeros())?;
    robot.advance(&mut Vec::new())
}

#[test]
fn a_drifted_wrist_is_turned_back_to_the_orientation_the_run_began_with() {
    if !crate::environment::in_private_network(
        "robot_through_tf::a_drifted_wrist_is_turned_back_to_the_orientation_the_run_began_with",
    ) {
        return;
    }
    let arm = Arm::start(Then::Drifts);
    let listener = Node::new(0).expect("a participant");
    let mut twists =
        listener.subscription::<TwistStamped>("/servo_node/delta_twist_cmds").expect("a reader");
    let mut robot = robot(1.0);
    let mut snapshot = Snapshot::empty();
    // The first observation waits for every pose, the static link included.
    robot.observe(&mut snapshot).expect("connects through /tf_static");
    let tool = snapshot.end_effector;
    assert!((tool - Vector3::new(0.3, 0.0, 0.4)).norm() < 1e-9, "{tool}");
    arm.connected.store(true, Ordering::Relaxed);
    for _ in 0..1500 {
        cycle(&mut robot, &mut snapshot).expect("a cycle");
        while let Some(t) = twists.take().expect("a twist") {
            let w = t.twist.angular;
            if w.z != 0.0 {
                // Held identity, now 0.2 rad about z: back about -z, 0.2 rad over 0.5 s.
                assert!((w.z + 0.4).abs() < 1e-9 && w.x.abs() < 1e-12 && w.y.abs() < 1e-12);
                return;
            }
        }
    }
    panic!("no angular twist after the wrist drifted");
}

#[test]
fn a_link_that_stops_makes_the_poses_behind_it_stale_by_the_links_name() {
    if !crate::environment::in_private_network(
        "robot_through_tf::a_link_that_stops_makes_the_poses_behind_it_stale_by_the_links_name",
    ) {
        return;
    }
    let arm = Arm::start(Then::FreezesTheWorld);
    let mut robot = robot(0.5);
    let mut snapshot = Snapshot::empty();
    robot.observe(&mut snapshot).expect("connects through /tf_static");
    // `world` is 0.1 along y of `table`, which is 0.5 along x of `base_link`.
    let pan = snapshot.objects.get("pan").expect("seen").position;
    let index = kitchen().objects.iter().position(|o| o.name == "pan").expect("in the scene");
    let expected = Vector3::new(0.5 + 0.1 * index as f64, 0.1, 0.0);
    assert!((pan - expected).norm() < 1e-9, "{pan} {expected}");
    arm.connected.store(true, Ordering::Relaxed);
    for _ in 0..1500 {
        match cycle(&mut robot, &mut snapshot) {
            Ok(()) => {}
            Err(e @ RobotError::Stale { .. }) => {
                let message = e.to_string();
                assert!(
                    message.contains("through the transform `table` -> `world` on /tf"),
                    "{message}"
                );
                return;
            }
            Err(e) => panic!("{e}"),
        }
    }
    panic!("the poses behind the frozen link never went stale");
}
