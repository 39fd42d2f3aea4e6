//! A simulated world as a ROS 2 robot: any [`executor::Robot`] the process steps itself (the
//! kinematic simulator by default, [`SimServer::with_robot`] for another, such as the MuJoCo
//! physics world) published on the topics of a [`TopicMap`] and stepped under the commands
//! received on them, so that `planner run --robot ros2` (or any ROS 2 controller) drives it as it
//! would drive a real arm.
//!
//! Each control period the server publishes the attributes, the gripper's joint, what is held
//! (when the map reads it), the objects' poses as motion capture sees them (with the scene's
//! noise) and, last, the end-effector's pose, all stamped with the world's time; then it steps the
//! world under the latest twist (metres per second, clipped by the world to the speed limit) and
//! gripper command. [`Pacing::RealTime`] steps every period of wall time whatever arrives, as a
//! real arm moves on; [`Pacing::Lockstep`] steps once the twist answering the latest state has
//! arrived (republishing that state every period until then), so a run takes as long as its
//! computation.
//!
//! [`SimServer::run_watched`] also shows each state it publishes to an
//! [`executor::observer::RunObserver`] (the live view of `planner sim serve --live`), in the
//! serving thread: an observer must not block (the live view's never does).

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use executor::{
    Robot,
    observer::RunObserver,
    robot::{RobotError, SimulatedRobot},
    snapshot::{AttrValue, Snapshot},
};
use nalgebra::Vector3;

use crate::dds::{DdsError, Node, Publication, Subscription};
use crate::msg::builtin_interfaces::Time;
use crate::msg::control_msgs::GripperCommand;
use crate::msg::geometry_msgs::{
    self, Point, Pose, PoseStamped, Quaternion, Transform, TransformStamped, TwistStamped,
};
use crate::msg::sensor_msgs::JointState;
use crate::msg::std_msgs::{self, Float64, Header};
use crate::msg::tf2_msgs::TFMessage;
use crate::robot_config::{AttributeKind, GripperCommandTopic, TfGroup, TopicMap};

/// How the served world's time passes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Pacing {
    /// One step per control period of wall time.
    RealTime,
    /// One step per twist answering the latest state.
    Lockstep,
}

/// Why serving stopped.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ServeError {
    /// The DDS side failed.
    #[error(transparent)]
    Dds(#[from] DdsError),
    /// The served world failed (a physics simulation that diverged).
    #[error("the served world failed: {0}")]
    World(#[from] RobotError),
}

/// The gripper command's subscription.
#[derive(Debug)]
enum GripperSubscription {
    Float64(Subscription<Float64>),
    Command(Subscription<GripperCommand>),
}

/// A simulated world served over ROS 2 (see the module).
pub struct SimServer {
    world: Box<dyn Robot>,
    /// The scene's name, for a watcher.
    scene: String,
    /// The scene's objects in order: pose source `i` is object `i - 1`.
    names: Vec<String>,
    map: TopicMap,
    /// The latest commands: a displacement for the next period, the gripper's openness.
    displacement: Vector3<f64>,
    openness: f64,
    snapshot: Snapshot,
    steps: u64,
    /// The stamp of the last twist received, if any.
    twist_stamp: Option<f64>,
    poses: Vec<(Publication<PoseStamped>, usize)>,
    tfs: Vec<(Publication<TFMessage>, TfGroup)>,
    joint: Publication<JointState>,
    bools: Vec<(Publication<std_msgs::Bool>, usize)>,
    texts: Vec<(Publication<std_msgs::String>, usize)>,
    held: Option<Publication<std_msgs::String>>,
    twist: Subscription<TwistStamped>,
    gripper: GripperSubscription,
    warned_frame: bool,
    node: Node,
}

impl std::fmt::Debug for SimServer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SimServer")
            .field("node", &self.node)
            .field("time", &self.world.time())
            .finish_non_exhaustive()
    }
}

fn stamp(time: f64, frame: &str) -> Header {
    Header { stamp: Time::from_seconds(time), frame_id: frame.to_string() }
}

impl SimServer {
    /// The scene's kinematic world in its initial state (`seed` drives the motion-capture
    /// noise), with a publication or subscription for every topic of `map`.
    pub fn new(scene: &sim::Scene, map: TopicMap, seed: u64) -> Result<Self, ServeError> {
        Self::with_robot(scene, map, Box::new(SimulatedRobot::new(scene, seed, None)))
    }

    /// `world` (a world of `scene` in its initial state that this process steps: the MuJoCo
    /// one, say) served on the topics of `map`.
    pub fn with_robot(
        scene: &sim::Scene,
        map: TopicMap,
        world: Box<dyn Robot>,
    ) -> Result<Self, ServeError> {
        let node = Node::new(map.domain_id)?;
        let mut poses = Vec::new();
        for (topic, index) in map.pose_stamped_topics() {
            poses.push((node.publication(topic)?, index));
        }
        // The end-effector (index 0) last, since a robot waits for it.
        poses.sort_by_key(|&(_, index)| index == 0);
        let mut tfs = Vec::new();
        for group in map.tf_groups() {
            tfs.push((node.publication(&group.topic)?, group));
        }
        let mut bools = Vec::new();
        let mut texts = Vec::new();
        for (index, a) in map.attributes.iter().enumerate() {
            match a.kind {
                AttributeKind::Bool => bools.push((node.publication(&a.topic)?, index)),
                AttributeKind::Text => texts.push((node.publication(&a.topic)?, index)),
            }
        }
        let gripper = match &map.gripper_command {
            GripperCommandTopic::Float64(t) => GripperSubscription::Float64(node.subscription(t)?),
            GripperCommandTopic::GripperCommand(t, _) => {
                GripperSubscription::Command(node.subscription(t)?)
            }
        };
        let held = map.held.as_deref().map(|t| node.publication(t)).transpose()?;
        Ok(Self {
            displacement: Vector3::zeros(),
            openness: world.arm().openness,
            world,
            scene: scene.name().to_owned(),
            names: scene.objects().iter().map(|o| o.name().to_owned()).collect(),
            snapshot: Snapshot::empty(),
            steps: 0,
            twist_stamp: None,
            poses,
            tfs,
            joint: node.publication(&map.gripper_state_topic)?,
            bools,
            texts,
            held,
            twist: node.subscription(&map.twist_topic)?,
            gripper,
            warned_frame: false,
            map,
            node,
        })
    }

    /// The served world's time, seconds.
    pub fn time(&self) -> f64 {
        self.world.time()
    }

    /// Pose source `index`'s position: 0 the end-effector (as its encoders give it, exact),
    /// else the object's as motion capture observed it.
    fn position(&self, index: usize) -> Vector3<f64> {
        match index {
            0 => self.world.arm().position,
            i => self
                .names
                .get(i - 1)
                .and_then(|name| self.snapshot.objects.get(name))
                .map_or(Vector3::zeros(), |o| o.position),
        }
    }

    /// Publishes the world's state at its current time.
    fn publish(&mut self) -> Result<(), ServeError> {
        self.world.observe(&mut self.snapshot)?;
        // The hand as published (its encoders, exact), for a watcher to see the same.
        self.snapshot.end_effector = self.world.arm().position;
        let time = self.world.time();
        let frame = self.map.base_frame.as_str();
        let attribute = |index: usize| {
            let a = &self.map.attributes[index];
            self.snapshot.objects.get(&a.object).and_then(|o| o.attributes.get(&a.attribute))
        };
        for (publication, index) in &self.bools {
            if let Some(&AttrValue::Bool(data)) = attribute(*index) {
                publication.publish(std_msgs::Bool { data })?;
            }
        }
        for (publication, index) in &self.texts {
            if let Some(v) = attribute(*index) {
                publication.publish(std_msgs::String { data: v.to_string() })?;
            }
        }
        let position = self.map.position_of(self.world.arm().openness);
        self.joint.publish(JointState {
            header: stamp(time, frame),
            name: vec![self.map.gripper_joint.clone()],
            position: vec![position],
            velocity: Vec::new(),
            effort: Vec::new(),
        })?;
        if let Some(held) = &self.held {
            let data = self.snapshot.held.clone().unwrap_or_default();
            held.publish(std_msgs::String { data })?;
        }
        for (publication, group) in &self.tfs {
            let transforms = group
                .frames
                .iter()
                .map(|(child, index)| {
                    let p = self.position(*index);
                    TransformStamped {
                        header: stamp(time, frame),
                        child_frame_id: child.clone(),
                        transform: Transform {
                            translation: geometry_msgs::Vector3 { x: p.x, y: p.y, z: p.z },
                            rotation: Quaternion::default(),
                        },
                    }
                })
                .collect();
            publication.publish(TFMessage { transforms })?;
        }
        for (publication, index) in &self.poses {
            let p = self.position(*index);
            publication.publish(PoseStamped {
                header: stamp(time, frame),
                pose: Pose {
                    position: Point { x: p.x, y: p.y, z: p.z },
                    orientation: Quaternion::default(),
                },
            })?;
        }
        Ok(())
    }

    /// Takes the commands received, keeping the latest of each.
    fn receive(&mut self) -> Result<(), ServeError> {
        let dt = self.world.period();
        while let Some(t) = self.twist.take()? {
            let v = &t.twist.linear;
            let velocity = Vector3::new(v.x, v.y, v.z);
            self.twist_stamp = Some(t.header.stamp.seconds());
            if t.header.frame_id != self.map.base_frame || !velocity.iter().all(|x| x.is_finite()) {
                if !self.warned_frame {
                    tracing::warn!(
                        frame_id = %t.header.frame_id,
                        "a twist not in {} or not finite: the arm holds still",
                        self.map.base_frame
                    );
                    self.warned_frame = true;
                }
                self.displacement = Vector3::zeros();
            } else {
                self.displacement = velocity * dt;
            }
        }
        let position = match &mut self.gripper {
            GripperSubscription::Float64(s) => {
                let mut last = None;
                while let Some(m) = s.take()? {
                    last = Some(m.data);
                }
                last
            }
            GripperSubscription::Command(s) => {
                let mut last = None;
                while let Some(m) = s.take()? {
                    last = Some(m.position);
                }
                last
            }
        };
        if let Some(p) = position.filter(|p| p.is_finite()) {
            self.openness = self.map.openness_of(p);
        }
        Ok(())
    }

    /// Serves until `stop` is set or the world's time reaches `max_time`; returns the steps made.
    pub fn run(
        &mut self,
        pacing: Pacing,
        max_time: f64,
        stop: &AtomicBool,
    ) -> Result<u64, ServeError> {
        self.run_watched(pacing, max_time, stop, &mut ())
    }

    /// [`SimServer::run`], showing `watcher` the world as it is served: `watching` with the
    /// first state published, then `step` with each new one (the same state published again
    /// while lockstep waits is not shown again).
    pub fn run_watched(
        &mut self,
        pacing: Pacing,
        max_time: f64,
        stop: &AtomicBool,
        watcher: &mut dyn RunObserver,
    ) -> Result<u64, ServeError> {
        let period = Duration::from_secs_f64(self.world.period());
        let half = self.world.period() / 2.0;
        let mut next = Instant::now();
        let mut first = true;
        while !stop.load(Ordering::Relaxed) && self.world.time() < max_time {
            self.publish()?;
            if std::mem::take(&mut first) {
                watcher.watching(&self.scene, &self.snapshot);
            } else {
                watcher.step(&self.snapshot, 0, None);
            }
            let mut published = Instant::now();
            // A server that fell behind (a slow machine) does not step in a burst to catch up.
            next = (next + period).max(published);
            loop {
                self.receive()?;
                if stop.load(Ordering::Relaxed) {
                    return Ok(self.steps);
                }
                match pacing {
                    Pacing::RealTime if Instant::now() >= next => break,
                    Pacing::Lockstep
                        if self.twist_stamp.is_some_and(|s| s >= self.world.time() - half) =>
                    {
                        break;
                    }
                    Pacing::Lockstep if published.elapsed() >= period => {
                        // Nobody answered yet: say the same again, for late joiners.
                        self.publish()?;
                        published = Instant::now();
                    }
                    _ => {}
                }
                std::thread::sleep(Duration::from_micros(200));
            }
            self.world.move_end_effector(self.displacement)?;
            self.world.drive_gripper(self.openness)?;
            self.world.advance(&mut Vec::new())?;
            self.steps += 1;
        }
        Ok(self.steps)
    }
}
