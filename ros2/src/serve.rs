//! The simulator as a ROS 2 robot: a [`sim::World`] published on the topics of a [`TopicMap`]
//! and stepped under the commands received on them, so that `planner run --robot ros2` (or any
//! ROS 2 controller) drives it as it would drive a real arm.
//!
//! Each control period the server publishes the attributes, the gripper's joint, what is held
//! (when the map reads it), the objects' poses as motion capture sees them (with the scene's
//! noise) and, last, the end-effector's pose, all stamped with the world's time; then it steps the
//! world under the latest twist (metres per second, clipped by the world to the speed limit) and
//! gripper command. [`Pacing::RealTime`] steps every period of wall time whatever arrives, as a
//! real arm moves on; [`Pacing::Lockstep`] steps once the twist answering the latest state has
//! arrived (republishing that state every period until then), so a run takes as long as its
//! computation.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use nalgebra::Vector3;
use sim::{World, command::Command, observation::Observation};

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
}

/// The gripper command's subscription.
#[derive(Debug)]
enum GripperSubscription {
    Float64(Subscription<Float64>),
    Command(Subscription<GripperCommand>),
}

/// A simulated world served over ROS 2 (see the module).
pub struct SimServer {
    world: World,
    map: TopicMap,
    command: Command,
    observation: Observation,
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
            .finish()
    }
}

fn stamp(time: f64, frame: &str) -> Header {
    Header { stamp: Time::from_seconds(time), frame_id: frame.to_string() }
}

impl SimServer {
    /// The scene's world in its initial state (`seed` drives the motion-capture noise), with a
    /// publication or subscription for every topic of `map`.
    pub fn new(scene: &sim::Scene, map: TopicMap, seed: u64) -> Result<Self, ServeError> {
        let node = Node::new(map.domain_id)?;
        let world = World::new(scene, seed);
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
            command: Command::hold(world.end_effector().openness()),
            world,
            observation: Observation::default(),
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

    /// The served world.
    pub fn world(&self) -> &World {
        &self.world
    }

    /// Pose source `index`'s position: 0 the end-effector (as its encoders give it, exact),
    /// else the object's as motion capture observed it.
    fn position(&self, index: usize) -> Vector3<f64> {
        match index {
            0 => self.world.end_effector().position(),
            i => self.observation.objects.get(i - 1).map_or(Vector3::zeros(), |o| o.position),
        }
    }

    /// Publishes the world's state at its current time.
    fn publish(&mut self) -> Result<(), ServeError> {
        self.world.observe_into(&mut self.observation);
        let time = self.world.time();
        let frame = self.map.base_frame.as_str();
        for (publication, index) in &self.bools {
            let a = &self.map.attributes[*index];
            let value =
                self.observation.object(&a.object).and_then(|o| o.attributes.get(&a.attribute));
            if let Some(sim::observation::AttributeValue::Bool(data)) = value {
                publication.publish(std_msgs::Bool { data })?;
            }
        }
        for (publication, index) in &self.texts {
            let a = &self.map.attributes[*index];
            let value =
                self.observation.object(&a.object).and_then(|o| o.attributes.get(&a.attribute));
            if let Some(v) = value {
                publication.publish(std_msgs::String { data: v.as_str().to_string() })?;
            }
        }
        let position = self.map.position_of(self.world.end_effector().openness());
        self.joint.publish(JointState {
            header: stamp(time, frame),
            name: vec![self.map.gripper_joint.clone()],
            position: vec![position],
            velocity: Vec::new(),
            effort: Vec::new(),
        })?;
        if let Some(held) = &self.held {
            let attached = self.world.end_effector().attached();
            let data =
                attached.map_or(String::new(), |id| self.world.object(id).name().to_string());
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
        let dt = self.world.time_step();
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
                self.command.displacement = Vector3::zeros();
            } else {
                self.command.displacement = velocity * dt;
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
            self.command.openness = self.map.openness_of(p);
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
        let period = Duration::from_secs_f64(self.world.time_step());
        let half = self.world.time_step() / 2.0;
        let mut next = Instant::now();
        while !stop.load(Ordering::Relaxed) && self.world.time() < max_time {
            self.publish()?;
            let mut published = Instant::now();
            // A server that fell behind (a slow machine) does not step in a burst to catch up.
            next = (next + period).max(published);
            loop {
                self.receive()?;
                if stop.load(Ordering::Relaxed) {
                    return Ok(self.world.steps());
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
            self.world.step(&self.command);
        }
        Ok(self.world.steps())
    }
}
