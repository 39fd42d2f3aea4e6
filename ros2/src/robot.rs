//! A ROS 2 arm as an [`executor::Robot`]: the world read from the topics of a [`TopicMap`]
//! (poses, the gripper's joint, attribute topics) and commanded on them (a `TwistStamped` for
//! the end-effector, the gripper's command), over one DDS participant.
//!
//! Its clock is the end-effector pose's stamps, counted from the first one; one
//! [`Robot::advance`] waits until a pose stamped a control period later arrives. What it checks,
//! each with the arm told to stop (a zero twist) before the error returns: every pose finite and
//! placed in the base frame through the TF tree of `/tf` and `/tf_static` ([`crate::tf_tree`]:
//! a `PoseStamped` at its stamp, a TF pose at its chain's latest common time; a frame no chain
//! joins is [`RobotError::Invalid`], a transform too old at the pose's stamp
//! [`RobotError::Stale`], each naming the frames), no object pose older than `max_pose_age` by
//! the stamps ([`RobotError::Stale`], naming the link that holds a TF chain back), an
//! end-effector pose a period on within `lost_timeout` of wall
//! time of each command ([`RobotError::Lost`]) and every topic heard from within
//! `connect_timeout` ([`RobotError::NeverHeard`]; a stop request meanwhile is
//! [`RobotError::Interrupted`]). Dropping the robot sends a last zero twist too.
//!
//! The twist's angular part holds the end-effector's orientation at the run's first pose
//! ([`crate::orientation_hold`]); the skills steer the position only.
//!
//! While it waits, the commands go out again every period, as a servo client streams them: DDS
//! delivers nothing to a reader it has not matched yet (volatile durability), so the first
//! twist can be lost to discovery, and an arm that steps once per answered state (`planner sim
//! serve --lockstep`, the CycloneDDS test robot) would otherwise wait for it as long as the run
//! waits for the arm. A driver that repeats a frozen pose is no longer taken for a live one.
//! The last twist is repeated once, a period late; from two periods late on, the twist sent is
//! zero (a servo client's watchdog): the arm does not move blind at the last speed for all of
//! `lost_timeout`, which stays the time after which the pose counts as lost.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use executor::{
    Robot,
    robot::{ArmState, RobotError},
    snapshot::{AttrValue, ObjectView, Snapshot},
};
use nalgebra::{Point3, UnitQuaternion, Vector3};

use crate::dds::{DdsError, Node, Publication, Subscription};
use crate::msg::builtin_interfaces::Time;
use crate::msg::control_msgs::GripperCommand;
use crate::msg::geometry_msgs::{self, PoseStamped, Twist, TwistStamped};
use crate::msg::sensor_msgs::JointState;
use crate::msg::std_msgs::{self, Float64, Header};
use crate::msg::tf2_msgs::TFMessage;
use crate::orientation_hold::{angular_velocity, orientation};
use crate::robot_config::{AttributeKind, GripperCommandTopic, PoseTopic, TopicMap};
use crate::tf_tree::{At, TfError, TfTree};

/// How long a wait sleeps between polls of the readers: short against the 20 ms period.
const POLL: Duration = Duration::from_micros(200);

/// How long a stop command waits for the arm's acknowledgement.
const STOP_WAIT: Duration = Duration::from_millis(200);
/// From this many control periods without the next end-effector pose on, the twist sent is
/// zero: no moving twist goes out later than two periods after the last pose.
const WATCHDOG_PERIODS: f64 = 2.0;

/// A position as of a stamp (seconds, the publisher's clock).
#[derive(Debug, Clone, Copy)]
struct Stamped {
    stamp: f64,
    position: Vector3<f64>,
}

/// A `PoseStamped` in a frame other than the base frame, waiting to be placed through the TF
/// tree at its stamp.
#[derive(Debug, Clone)]
struct Unplaced {
    stamp: f64,
    frame: String,
    position: Vector3<f64>,
    rotation: Option<UnitQuaternion<f64>>,
}

/// The gripper command's publication.
#[derive(Debug)]
enum GripperPublication {
    Float64(Publication<Float64>),
    Command(Publication<GripperCommand>, f64),
}

/// A ROS 2 robot over DDS (see the module).
pub struct Ros2Robot {
    map: TopicMap,
    period: f64,
    speed_limit: f64,
    /// One view per scene object, in scene order, whose positions [`Robot::observe`] refreshes.
    views: Vec<(String, ObjectView)>,
    /// Pose sources: 0 the end-effector, `1 + i` the scene's object `i`.
    poses: Vec<Option<Stamped>>,
    pose_subs: Vec<(Subscription<PoseStamped>, usize)>,
    /// Every TF topic, whether static, and its name.
    tf_subs: Vec<(Subscription<TFMessage>, bool, String)>,
    /// `/tf` and `/tf_static` composed.
    tree: TfTree,
    /// The TF pose sources: child frame, source index.
    tf_frames: Vec<(String, usize)>,
    /// Per pose source, the newest `PoseStamped` not yet placed in the base frame.
    unplaced: Vec<Option<Unplaced>>,
    /// Per pose source, why it could not be placed yet (while connecting).
    unplaced_why: Vec<Option<String>>,
    /// Per TF pose source, the dynamic link whose newest sample is oldest: what a stale or
    /// lost pose is waiting for.
    held_back: Vec<Option<String>>,
    joint: Subscription<JointState>,
    openness: Option<Stamped>,
    bool_subs: Vec<(Subscription<std_msgs::Bool>, usize)>,
    text_subs: Vec<(Subscription<std_msgs::String>, usize)>,
    attributes: Vec<Option<AttrValue>>,
    held_sub: Option<Subscription<std_msgs::String>>,
    held: Option<Option<String>>,
    twist: Publication<TwistStamped>,
    gripper: GripperPublication,
    /// The first end-effector stamp: the clock's zero.
    origin: Option<f64>,
    /// Whether every source has been heard from (a pose that cannot be placed is waited for
    /// until then, and an error after).
    connected: bool,
    /// The twist's velocity and the gripper's position last commanded, sent again while a
    /// cycle waits.
    commanded: (Vector3<f64>, Option<f64>),
    /// The angular part of the twist last commanded: holding the orientation.
    commanded_angular: Vector3<f64>,
    /// The end-effector's latest orientation in the base frame (`None`: its pose carries none,
    /// a quaternion that is not a unit one).
    orientation: Option<UnitQuaternion<f64>>,
    /// The orientation held: the end-effector's at the run's first pose.
    held_orientation: Option<UnitQuaternion<f64>>,
    interrupt: Option<&'static AtomicBool>,
    // Last: dropped after every reader and writer made from it.
    node: Node,
}

impl std::fmt::Debug for Ros2Robot {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Ros2Robot").field("node", &self.node).field("time", &self.time()).finish()
    }
}

fn transport(error: DdsError) -> RobotError {
    RobotError::Transport(Box::new(error))
}

fn invalid(source: &str, why: String) -> RobotError {
    RobotError::Invalid { source_name: source.to_string(), why }
}

/// A transform the TF tree refused.
fn tf_invalid(topic: &str, error: &TfError) -> RobotError {
    invalid(topic, error.to_string())
}

/// `position` if the pose is finite.
fn checked(
    source: &str,
    p: &geometry_msgs::Vector3,
    q: &geometry_msgs::Quaternion,
) -> Result<Vector3<f64>, RobotError> {
    let values = [p.x, p.y, p.z, q.x, q.y, q.z, q.w];
    if !values.iter().all(|v| v.is_finite()) {
        return Err(invalid(source, format!("a pose that is not finite: {values:?}")));
    }
    Ok(Vector3::new(p.x, p.y, p.z))
}

impl Ros2Robot {
    /// Joins the map's DDS domain and opens every subscription and publication for a robot of
    /// world `world` (its objects' shapes, its control period and speed limit; no simulator
    /// type). Nothing is waited for: the first [`Robot::observe`] waits for every topic's first
    /// message.
    pub fn connect(map: TopicMap, world: &world::WorldDescription) -> Result<Self, RobotError> {
        let node = Node::new(map.domain_id).map_err(transport)?;
        // Every topic with its QoS from robot.yaml (crate::qos has the defaults).
        fn reader<M: crate::cdr::Message>(
            node: &Node,
            map: &TopicMap,
            topic: &str,
        ) -> Result<Subscription<M>, RobotError> {
            node.subscription_with(topic, Some(&map.reader_qos(topic))).map_err(transport)
        }
        fn writer<M: crate::cdr::Message>(
            node: &Node,
            map: &TopicMap,
            topic: &str,
        ) -> Result<Publication<M>, RobotError> {
            node.publication_with(topic, Some(&map.writer_qos(topic))).map_err(transport)
        }
        let mut pose_subs = Vec::new();
        for (topic, index) in map.pose_stamped_topics() {
            pose_subs.push((reader(&node, &map, topic)?, index));
        }
        let mut tf_subs = Vec::new();
        for (topic, is_static) in map.tf_topics() {
            tf_subs.push((reader(&node, &map, &topic)?, is_static, topic));
        }
        let tf_frames = map
            .pose_sources()
            .enumerate()
            .filter_map(|(index, source)| match source {
                PoseTopic::Tf { child_frame_id, .. } => Some((child_frame_id.clone(), index)),
                PoseTopic::PoseStamped { .. } => None,
            })
            .collect();
        let mut bool_subs = Vec::new();
        let mut text_subs = Vec::new();
        for (index, a) in map.attributes.iter().enumerate() {
            match a.kind {
                AttributeKind::Bool => bool_subs.push((reader(&node, &map, &a.topic)?, index)),
                AttributeKind::Text => text_subs.push((reader(&node, &map, &a.topic)?, index)),
            }
        }
        let held_sub = map.held.as_deref().map(|t| reader(&node, &map, t)).transpose()?;
        let gripper = match &map.gripper_command {
            GripperCommandTopic::Float64(topic) => {
                GripperPublication::Float64(writer(&node, &map, topic)?)
            }
            GripperCommandTopic::GripperCommand(topic, effort) => {
                GripperPublication::Command(writer(&node, &map, topic)?, *effort)
            }
        };
        let sources = 1 + map.objects.len();
        let views = world
            .objects
            .iter()
            .map(|o| (o.name.clone(), executor::robot::object_view(&o.shape, o.position)))
            .collect();
        Ok(Self {
            period: world.control_period,
            speed_limit: world.speed_limit,
            views,
            poses: vec![None; sources],
            pose_subs,
            tf_subs,
            tree: TfTree::default(),
            tf_frames,
            unplaced: vec![None; sources],
            unplaced_why: vec![None; sources],
            held_back: vec![None; sources],
            joint: reader(&node, &map, &map.gripper_state_topic)?,
            openness: None,
            bool_subs,
            text_subs,
            attributes: vec![None; map.attributes.len()],
            held_sub,
            held: None,
            twist: writer(&node, &map, &map.twist_topic)?,
            gripper,
            origin: None,
            connected: false,
            commanded: (Vector3::zeros(), None),
            commanded_angular: Vector3::zeros(),
            orientation: None,
            held_orientation: None,
            interrupt: None,
            map,
            node,
        })
    }

    /// Ends waits early once `flag` is set (by a SIGINT handler).
    pub fn with_interrupt(mut self, flag: &'static AtomicBool) -> Self {
        self.interrupt = Some(flag);
        self
    }

    fn interrupted(&self) -> bool {
        self.interrupt.is_some_and(|f| f.load(Ordering::Relaxed))
    }

    /// The name of pose source `index`, for messages.
    fn source_name(&self, index: usize) -> String {
        match index {
            0 => format!("the end-effector pose {}", self.map.end_effector.describe()),
            i => {
                let o = &self.map.objects[i - 1];
                format!("`{}`'s pose {}", o.name, o.source.describe())
            }
        }
    }

    /// The end-effector's latest stamp, the clock before its origin is taken off.
    fn stamp(&self) -> f64 {
        self.poses[0].map_or(0.0, |p| p.stamp)
    }

    /// The pose of source `index` as of `stamp`, if not older than the one kept; `rotation`
    /// (the end-effector's orientation) is kept for source 0 only.
    fn set_pose(
        &mut self,
        index: usize,
        stamp: f64,
        position: Vector3<f64>,
        rotation: Option<UnitQuaternion<f64>>,
    ) {
        let newer = self.poses[index].is_none_or(|p| p.stamp <= stamp);
        if index == 0 && newer {
            if self.origin.is_none() {
                self.origin = Some(stamp);
                self.held_orientation = rotation;
            }
            self.orientation = rotation;
        }
        if newer {
            self.poses[index] = Some(Stamped { stamp, position });
        }
    }

    /// The source's name, with the link that holds a TF pose's time back when there is one.
    fn source_name_held_back(&self, index: usize) -> String {
        let name = self.source_name(index);
        match &self.held_back[index] {
            Some(link) => format!("{name}, through {link}"),
            None => name,
        }
    }

    /// Whether the run is still waiting for the first message of every source.
    fn connecting(&self) -> bool {
        !self.connected
    }

    /// Takes every message waiting on every subscription, keeping the latest of each source;
    /// poses in other frames than the base frame are placed through the TF tree.
    fn pump(&mut self) -> Result<(), RobotError> {
        let base = self.map.base_frame.clone();
        let mut tf_heard = false;
        for (sub, is_static, topic) in &mut self.tf_subs {
            while let Some(m) = sub.take().map_err(transport)? {
                for t in &m.transforms {
                    self.tree.insert(t, *is_static, topic).map_err(|e| tf_invalid(topic, &e))?;
                    tf_heard = true;
                }
            }
        }
        for s in 0..self.pose_subs.len() {
            while let Some(m) = self.pose_subs[s].0.take().map_err(transport)? {
                let index = self.pose_subs[s].1;
                let p = &m.pose.position;
                let point = geometry_msgs::Vector3 { x: p.x, y: p.y, z: p.z };
                let name = self.source_name(index);
                let q = &m.pose.orientation;
                let at = checked(&name, &point, q)?;
                let rotation = orientation(q.x, q.y, q.z, q.w);
                let (stamp, frame) = (m.header.stamp.seconds(), m.header.frame_id);
                if frame == base {
                    self.set_pose(index, stamp, at, rotation);
                } else if self.unplaced[index].as_ref().is_none_or(|u| u.stamp <= stamp) {
                    self.unplaced[index] = Some(Unplaced { stamp, frame, position: at, rotation });
                }
            }
        }
        self.place_unplaced()?;
        if tf_heard {
            self.place_tf_sources()?;
        }
        while let Some(m) = self.joint.take().map_err(transport)? {
            // Other publishers on /joint_states (the arm's joints) leave the gripper's out.
            let Some(i) = m.name.iter().position(|n| *n == self.map.gripper_joint) else {
                continue;
            };
            let topic = &self.map.gripper_state_topic;
            let Some(&position) = m.position.get(i) else {
                return Err(invalid(topic, format!("joint `{}` has no position", m.name[i])));
            };
            if !position.is_finite() {
                return Err(invalid(topic, format!("joint `{}` at {position}", m.name[i])));
            }
            let openness = self.map.openness_of(position);
            let stamp = m.header.stamp.seconds();
            self.openness = Some(Stamped { stamp, position: Vector3::new(openness, 0.0, 0.0) });
        }
        for (sub, index) in &mut self.bool_subs {
            while let Some(m) = sub.take().map_err(transport)? {
                self.attributes[*index] = Some(AttrValue::Bool(m.data));
            }
        }
        for (sub, index) in &mut self.text_subs {
            while let Some(m) = sub.take().map_err(transport)? {
                self.attributes[*index] = Some(AttrValue::Text(m.data));
            }
        }
        if let Some(sub) = &mut self.held_sub {
            while let Some(m) = sub.take().map_err(transport)? {
                let held = (!m.data.is_empty()).then_some(m.data);
                if let Some(name) =
                    held.as_ref().filter(|n| !self.views.iter().any(|(v, _)| v == *n))
                {
                    let topic = self.map.held.clone().unwrap_or_default();
                    return Err(invalid(&topic, format!("holds `{name}`, not a scene object")));
                }
                self.held = Some(held);
            }
        }
        Ok(())
    }

    /// Places the `PoseStamped`s in other frames at their stamps, through the TF tree; a
    /// transform held at most `max_pose_age` past its newest sample. While connecting, one that
    /// cannot be placed yet waits (saying why); later it ends the run.
    fn place_unplaced(&mut self) -> Result<(), RobotError> {
        let base = self.map.base_frame.clone();
        let tolerance = self.map.max_pose_age;
        for index in 0..self.unplaced.len() {
            let Some(u) = self.unplaced[index].take() else { continue };
            let at = At::Stamp { stamp: u.stamp, tolerance };
            match self.tree.lookup(&base, &u.frame, at) {
                Ok(found) => {
                    let placed = found.transform * Point3::from(u.position);
                    let rotation = u.rotation.map(|r| found.transform.rotation * r);
                    self.unplaced_why[index] = None;
                    self.set_pose(index, u.stamp, placed.coords, rotation);
                }
                Err(e) if self.connecting() => {
                    self.unplaced_why[index] = Some(e.to_string());
                    self.unplaced[index] = Some(u);
                }
                Err(TfError::Stale { parent, child, topic, age, .. }) => {
                    let source_name = format!(
                        "{} in `{}`, through the transform `{parent}` -> `{child}` on {topic}",
                        self.source_name(index),
                        u.frame
                    );
                    return Err(RobotError::Stale { source_name, age, max_age: tolerance });
                }
                Err(e) => {
                    let why = format!(
                        "frame id `{}`, expected `{base}` or a frame TF links to it ({e})",
                        u.frame
                    );
                    return Err(invalid(&self.source_name(index), why));
                }
            }
        }
        Ok(())
    }

    /// Looks the TF pose sources up in the tree at their latest common time.
    fn place_tf_sources(&mut self) -> Result<(), RobotError> {
        let base = self.map.base_frame.clone();
        for f in 0..self.tf_frames.len() {
            let index = self.tf_frames[f].1;
            match self.tree.lookup(&base, &self.tf_frames[f].0, At::Latest) {
                Ok(found) => {
                    self.unplaced_why[index] = None;
                    self.held_back[index] = found.oldest.map(|(parent, child, topic)| {
                        format!("the transform `{parent}` -> `{child}` on {topic}")
                    });
                    // A chain of static links only has no time of its own: it is always now.
                    let stamp = found.stamp.unwrap_or_else(|| self.stamp());
                    let (at, rotation) =
                        (found.transform.translation.vector, found.transform.rotation);
                    self.set_pose(index, stamp, at, Some(rotation));
                }
                Err(e) if self.connecting() => self.unplaced_why[index] = Some(e.to_string()),
                Err(e) => return Err(invalid(&self.source_name(index), e.to_string())),
            }
        }
        Ok(())
    }

    /// The topics nothing has been heard from yet.
    fn missing(&self) -> Vec<String> {
        let mut missing: Vec<String> = (0..self.poses.len())
            .filter(|&i| self.poses[i].is_none())
            .map(|i| match &self.unplaced_why[i] {
                Some(why) => format!("{} ({why})", self.source_name(i)),
                None => self.source_name(i),
            })
            .collect();
        if self.openness.is_none() {
            missing.push(format!("the gripper joint on {}", self.map.gripper_state_topic));
        }
        for (a, value) in self.map.attributes.iter().zip(&self.attributes) {
            if value.is_none() {
                missing.push(a.topic.clone());
            }
        }
        if let (Some(topic), None) = (&self.map.held, &self.held) {
            missing.push(topic.clone());
        }
        missing
    }

    /// Waits until every source has sent a message, at most `connect_timeout`.
    fn connect_wait(&mut self) -> Result<(), RobotError> {
        let deadline = Instant::now() + Duration::from_secs_f64(self.map.connect_timeout);
        loop {
            self.pump()?;
            let missing = self.missing();
            if missing.is_empty() {
                self.connected = true;
                return Ok(());
            }
            if self.interrupted() {
                let waiting_for = format!("the robot's first messages: {}", missing.join(", "));
                return Err(RobotError::Interrupted { waiting_for });
            }
            if Instant::now() >= deadline {
                return Err(RobotError::NeverHeard {
                    sources: missing.join(", "),
                    within: self.map.connect_timeout,
                });
            }
            std::thread::sleep(POLL);
        }
    }

    /// Sends a zero twist, then returns `error`: no error leaves the arm moving.
    fn halt(&mut self, error: RobotError) -> RobotError {
        if let Err(e) = self.stop() {
            tracing::warn!(error = %e, "the zero twist after a robot error was not sent");
        }
        error
    }

    fn publish_twist(&self, linear: Vector3<f64>, angular: Vector3<f64>) -> Result<(), RobotError> {
        self.twist.publish(self.twist_of(linear, angular)).map_err(transport)
    }

    fn publish_gripper(&self, position: f64) -> Result<(), RobotError> {
        let sent = match &self.gripper {
            GripperPublication::Float64(p) => p.publish(Float64 { data: position }),
            GripperPublication::Command(p, max_effort) => {
                p.publish(GripperCommand { position, max_effort: *max_effort })
            }
        };
        sent.map_err(transport)
    }

    /// The last commands again, answering the same pose; the twist zero when `halted`.
    fn resend(&self, halted: bool) -> Result<(), RobotError> {
        let (velocity, gripper) = self.commanded;
        if halted {
            self.publish_twist(Vector3::zeros(), Vector3::zeros())?;
        } else {
            self.publish_twist(velocity, self.commanded_angular)?;
        }
        gripper.map_or(Ok(()), |position| self.publish_gripper(position))
    }

    /// A zero twist the arm has acknowledged (or `STOP_WAIT` passed): the process may end now.
    fn publish_stop(&self) -> Result<(), RobotError> {
        let acknowledged = self
            .twist
            .publish_acknowledged(self.twist_of(Vector3::zeros(), Vector3::zeros()), STOP_WAIT)
            .map_err(transport)?;
        if !acknowledged {
            tracing::warn!("the arm did not acknowledge the zero twist within {STOP_WAIT:?}");
        }
        Ok(())
    }

    fn twist_of(&self, velocity: Vector3<f64>, angular: Vector3<f64>) -> TwistStamped {
        TwistStamped {
            header: Header {
                stamp: Time::from_seconds(self.stamp()),
                frame_id: self.map.base_frame.clone(),
            },
            twist: Twist {
                linear: geometry_msgs::Vector3 { x: velocity.x, y: velocity.y, z: velocity.z },
                angular: geometry_msgs::Vector3 { x: angular.x, y: angular.y, z: angular.z },
            },
        }
    }

    fn check_ages(&self) -> Result<(), RobotError> {
        let now = self.stamp();
        let max_age = self.map.max_pose_age;
        for i in 1..self.poses.len() {
            if let Some(p) = self.poses[i].filter(|p| now - p.stamp > max_age) {
                let source_name = self.source_name_held_back(i);
                return Err(RobotError::Stale { source_name, age: now - p.stamp, max_age });
            }
        }
        if let Some(g) = self.openness.filter(|g| now - g.stamp > max_age) {
            let source_name = format!("the gripper joint on {}", self.map.gripper_state_topic);
            return Err(RobotError::Stale { source_name, age: now - g.stamp, max_age });
        }
        Ok(())
    }
}

impl Robot for Ros2Robot {
    fn time(&self) -> f64 {
        self.origin.map_or(0.0, |o| self.stamp() - o)
    }

    fn period(&self) -> f64 {
        self.period
    }

    fn observe(&mut self, snapshot: &mut Snapshot) -> Result<(), RobotError> {
        let read = if self.connecting() { self.connect_wait() } else { self.pump() };
        if let Err(e) = read.and_then(|()| self.check_ages()) {
            return Err(self.halt(e));
        }
        snapshot.time = self.time();
        snapshot.end_effector = self.poses[0].map_or(Vector3::zeros(), |p| p.position);
        snapshot.openness = self.openness.map_or(0.0, |g| g.position.x);
        snapshot.held_known = self.held_sub.is_some();
        snapshot.held = self.held.clone().flatten();
        for (i, (name, view)) in self.views.iter_mut().enumerate() {
            if let Some(p) = self.poses[1 + i] {
                view.position = p.position;
            }
            for (a, value) in self.map.attributes.iter().zip(&self.attributes) {
                if let Some(v) = value.as_ref().filter(|_| a.object == *name) {
                    view.attributes.insert(a.attribute.clone(), v.clone());
                }
            }
            snapshot.refresh(name, view);
        }
        Ok(())
    }

    fn arm(&self) -> ArmState {
        ArmState {
            position: self.poses[0].map_or(Vector3::zeros(), |p| p.position),
            openness: self.openness.map_or(0.0, |g| g.position.x),
            held: false,
        }
    }

    /// Publishes `displacement / period` as the twist, stamped with the pose it answers, and
    /// clipped to the scene's speed limit once more (the loop clips it already).
    fn move_end_effector(&mut self, displacement: Vector3<f64>) -> Result<(), RobotError> {
        let mut velocity = displacement / self.period;
        if !velocity.iter().all(|v| v.is_finite()) {
            velocity = Vector3::zeros();
        }
        let speed = velocity.norm();
        if speed > self.speed_limit {
            velocity *= self.speed_limit / speed;
        }
        self.commanded.0 = velocity;
        // The orientation is held, not steered (crate::orientation_hold).
        self.commanded_angular = match (&self.held_orientation, &self.orientation) {
            (Some(held), Some(now)) => angular_velocity(held, now),
            _ => Vector3::zeros(),
        };
        self.publish_twist(velocity, self.commanded_angular)
    }

    fn drive_gripper(&mut self, openness: f64) -> Result<(), RobotError> {
        let position = self.map.position_of(openness);
        self.commanded.1 = Some(position);
        self.publish_gripper(position)
    }

    /// Waits for the end-effector pose one period on, sending the commands again every period
    /// meanwhile: the last twist once, while the pose is less than `WATCHDOG_PERIODS` late,
    /// then zero; no such pose within `lost_timeout` ends the run.
    fn advance(
        &mut self,
        _perturbed: &mut Vec<executor::report::PerturbationReport>,
    ) -> Result<(), RobotError> {
        let target = self.stamp() + self.period / 2.0;
        let period = Duration::from_secs_f64(self.period);
        let watchdog = period.mul_f64(WATCHDOG_PERIODS);
        let waiting = Instant::now();
        let mut sent = waiting;
        let mut resent = false;
        loop {
            if let Err(e) = self.pump() {
                return Err(self.halt(e));
            }
            if self.stamp() >= target || self.interrupted() {
                return Ok(());
            }
            if sent.elapsed() >= period {
                // A lost datagram is made up for once; an arm whose pose stays away is stopped.
                let halted = resent || waiting.elapsed() >= watchdog;
                if let Err(e) = self.resend(halted) {
                    return Err(self.halt(e));
                }
                resent = true;
                sent = Instant::now();
            }
            if waiting.elapsed().as_secs_f64() > self.map.lost_timeout {
                let lost = RobotError::Lost {
                    source_name: format!(
                        "{} (none a period on for lost_timeout, {} s)",
                        self.source_name_held_back(0),
                        self.map.lost_timeout
                    ),
                    after: self.time(),
                };
                return Err(self.halt(lost));
            }
            std::thread::sleep(POLL);
        }
    }

    /// A zero twist, waited on until acknowledged (at most `STOP_WAIT`).
    fn stop(&mut self) -> Result<(), RobotError> {
        self.commanded.0 = Vector3::zeros();
        self.commanded_angular = Vector3::zeros();
        self.publish_stop()
    }
}

impl Drop for Ros2Robot {
    /// The last word to the arm is a zero twist, however the robot goes away.
    fn drop(&mut self) {
        if let Err(e) = self.publish_stop() {
            tracing::warn!(error = %e, "the final zero twist was not sent");
        }
        // rustdds can count a sample as acknowledged before its datagram has left; a reader
        // that missed it asks again within a heartbeat, which this participant must outlive.
        std::thread::sleep(STOP_WAIT);
    }
}
