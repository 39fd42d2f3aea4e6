//! `robot.yaml`: which ROS 2 topics carry the world a domain's robot works in, and the bounds the
//! robot is held to. Every key has a default that follows ROS conventions, so an empty file (or
//! none) is a valid map:
//!
//! | what                  | default message and topic                                        |
//! |-----------------------|------------------------------------------------------------------|
//! | each object's pose    | `geometry_msgs/msg/PoseStamped` on `/<object>/pose` (motion capture drivers' one topic per rigid body), or `tf2_msgs/msg/TFMessage` on `/tf` with `poses: tf2_msgs/msg/TFMessage` |
//! | the end-effector pose | `geometry_msgs/msg/PoseStamped` on `/end_effector/pose`           |
//! | the gripper's state   | `sensor_msgs/msg/JointState` on `/joint_states`, joint `gripper_joint` from `closed: 0.0` to `open: 0.04` (openness 0 … 100) |
//! | attributes            | per scene attribute, ROSPlan style: `std_msgs/msg/Bool` (`lit`, `pressed`) or `std_msgs/msg/String` (`temperature`) on `/<object>/<attribute>`; `none`: not published (not read, not waited for) |
//! | what the gripper holds| not read (perception falls back to geometry); `held: /gripper/held` reads a `std_msgs/msg/String` (empty: nothing) |
//! | end-effector command  | `geometry_msgs/msg/TwistStamped` on `/servo_node/delta_twist_cmds` (MoveIt Servo's default) |
//! | gripper command       | `std_msgs/msg/Float64` on `/gripper/command` (the joint position), or `control_msgs/msg/GripperCommand` |
//!
//! Poses are placed in `base_frame` (default `base_link`) through the TF tree of `/tf` and
//! `/tf_static` ([`crate::tf_tree`]): a `PoseStamped` in another frame at its stamp, a
//! `TFMessage` pose's child frame at its chain's latest common time. `qos:` sets reliability,
//! durability and depth per topic over the defaults of [`crate::qos`] (readers best effort and
//! volatile, which match every writer; `/tf_static` reliable and transient-local). A pose older
//! than `max_pose_age` seconds (by the message stamps, default 0.1) stops the arm; no end-effector
//! pose a period on within `lost_timeout` seconds of wall time (default 1) ends the run as a lost
//! publisher; the first message of every topic read must arrive within `connect_timeout`
//! seconds (default 30). An entry changes only what it gives: `end_effector: {topic:
//! /tool0/pose}` keeps the `PoseStamped` type, `gripper: {command: {topic: /hand}}` the
//! `Float64`.
//! Unknown keys, message types, objects and attributes are errors at their line and column.
//!
//! ```
//! use planner_ros2::{robot_config::{PoseTopic, RobotFile}, RobotConfig};
//!
//! // The world the robot works in: here the kitchen scene's description.
//! let scene = sim::Scene::from_yaml_file("../domains/kitchen/scene.yaml")?.description();
//! let text = "base_frame: world\nobjects:\n  croissant:\n    type: tf2_msgs/msg/TFMessage\n";
//! let map = RobotConfig::from_yaml(text, "robot.yaml".as_ref())?.resolve(&scene)?;
//! // No file at all is the defaults.
//! assert_eq!(RobotFile::defaults().resolve(&scene)?.end_effector.topic(), "/end_effector/pose");
//! assert_eq!(map.base_frame, "world");
//! let croissant = map.objects.iter().find(|o| o.name == "croissant").expect("in the scene");
//! assert_eq!(croissant.source, PoseTopic::Tf { topic: "/tf".into(), child_frame_id: "croissant".into() });
//! let pan = map.objects.iter().find(|o| o.name == "pan").expect("in the scene");
//! assert_eq!(pan.source, PoseTopic::PoseStamped { topic: "/pan/pose".into() });
//! assert!(map.attributes.iter().any(|a| a.topic == "/stove4/lit"));
//! assert_eq!(map.twist_topic, "/servo_node/delta_twist_cmds");
//!
//! // An object the scene does not have is an error at its line.
//! let err = RobotConfig::from_yaml("objects:\n  bagel: {type: tf2_msgs/msg/TFMessage}\n", "robot.yaml".as_ref())?
//!     .resolve(&scene)
//!     .expect_err("no bagel");
//! assert!(err.to_string().contains("robot.yaml:2:3"), "{err}");
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Deserialize;
use world::WorldDescription;

use crate::qos::{MAX_DEPTH, Qos, QosConfig, Role};

/// The dynamic TF topic: always read, into the TF tree every pose is placed through.
pub const TF_TOPIC: &str = "/tf";
/// The static TF topic (transient-local, as ROS 2's static broadcasters publish): always read.
pub const TF_STATIC_TOPIC: &str = "/tf_static";

/// A ROS 2 topic name as `robot.yaml` gives it: `/`-separated tokens of letters, digits and `_`,
/// none starting with a digit (ROS 2's rules, without `~` and `{}` substitutions).
/// Read from a YAML string only: a `null`, a number or a boolean is no topic name (`pressed:
/// null` would otherwise become the relative topic `null`).
#[derive(Debug, Clone, PartialEq, Eq, schemars::JsonSchema)]
pub struct Topic(
    #[schemars(regex(pattern = r"^/?[A-Za-z_][A-Za-z0-9_]*(/[A-Za-z_][A-Za-z0-9_]*)*$"))]
    #[schemars(length(max = 247))]
    String,
);

/// The longest fully qualified topic name ROS 2 accepts: rmw's `RMW_TOPIC_MAX_NAME_LENGTH`, 255
/// less 8 characters it keeps for the DDS prefixes (`rt/`, `rq/`, `rr/`) and suffixes
/// (`Request`, `Reply`). A longer name passes no ROS 2 node's check, and breaks discovery here.
pub const MAX_TOPIC_NAME_LENGTH: usize = 255 - 8;

impl<'de> Deserialize<'de> for Topic {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct Name;
        impl serde::de::Visitor<'_> for Name {
            type Value = Topic;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a ROS 2 topic name (a string)")
            }
            fn visit_str<E: serde::de::Error>(self, name: &str) -> Result<Topic, E> {
                Topic::try_from(name.to_owned()).map_err(E::custom)
            }
        }
        // `deserialize_any`: the parser reports `null`, `7` and `true` as what they are, so
        // the visitor refuses them, at their place.
        deserializer.deserialize_any(Name)
    }
}

impl Topic {
    /// The name, as written.
    pub fn as_str(&self) -> &str {
        &self.0
    }
}

impl TryFrom<String> for Topic {
    type Error = String;

    fn try_from(name: String) -> Result<Self, String> {
        // A relative name is expanded with a leading `/` (the node's namespace, `/` here).
        let expanded = name.chars().count() + usize::from(!name.starts_with('/'));
        if expanded > MAX_TOPIC_NAME_LENGTH {
            Err(format!(
                "a topic name of {expanded} characters is longer than ROS 2 allows \
                 ({MAX_TOPIC_NAME_LENGTH}, rmw's limit)"
            ))
        } else if is_topic_name(&name) {
            Ok(Self(name))
        } else {
            Err(format!(
                "`{name}` is not a ROS 2 topic name (`/`-separated tokens of letters, digits and \
                 `_`, none starting with a digit)"
            ))
        }
    }
}

/// `topic` with its leading `/` (a relative name is in the root namespace here).
pub fn absolute(topic: &str) -> String {
    format!("/{}", topic.trim_start_matches('/'))
}

/// Whether `name` is a topic name ROS 2 accepts (absolute or relative, no substitutions).
fn is_topic_name(name: &str) -> bool {
    let tokens = name.strip_prefix('/').unwrap_or(name);
    !tokens.is_empty()
        && tokens.split('/').all(|t| {
            t.chars().next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
                && t.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        })
}

/// An attribute's "topic" that says nothing publishes it (`attributes: {button: {pressed:
/// none}}`). A word rather than YAML's null: a value left out by mistake (`pressed:`) is null,
/// and stays an error at its place.
pub const NOT_PUBLISHED: &str = "none";

/// Where a pose comes from: its message type and topic, each the default when left out, so
/// `{topic: /tool0/pose}` changes the topic alone.
#[derive(Debug, Clone, PartialEq, Eq, Default, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PoseConfig {
    /// The message type: default `poses` for an object, `geometry_msgs/msg/PoseStamped` for the
    /// end-effector.
    #[serde(rename = "type", default)]
    pub kind: Option<PoseDefault>,
    /// Default `/<object>/pose` (`/end_effector/pose`) for a `PoseStamped`, `/tf` for a
    /// `TFMessage`.
    #[serde(default)]
    pub topic: Option<Topic>,
    /// For a `tf2_msgs/msg/TFMessage` only: the transform's child frame, default the object's
    /// name (`end_effector` for the end-effector).
    #[serde(default)]
    pub child_frame_id: Option<String>,
}

impl PoseConfig {
    /// The source of body `name`, its type `kind` unless the entry gives one, its
    /// `PoseStamped` topic `stamped_topic` unless the entry gives one.
    pub fn source(&self, kind: PoseDefault, name: &str, stamped_topic: String) -> PoseTopic {
        match self.kind.unwrap_or(kind) {
            PoseDefault::PoseStamped => PoseTopic::PoseStamped {
                topic: self.topic.as_ref().map_or(stamped_topic, |t| t.0.clone()),
            },
            PoseDefault::Tf => PoseTopic::Tf {
                topic: self.topic.as_ref().map_or("/tf".to_string(), |t| t.0.clone()),
                child_frame_id: self.child_frame_id.clone().unwrap_or_else(|| name.to_string()),
            },
        }
    }
}

/// A pose's message type; as `poses`, the type of objects without an entry under `objects`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, schemars::JsonSchema)]
pub enum PoseDefault {
    /// `geometry_msgs/msg/PoseStamped` on `/<object>/pose`.
    #[default]
    #[serde(rename = "geometry_msgs/msg/PoseStamped")]
    PoseStamped,
    /// `tf2_msgs/msg/TFMessage` on `/tf`, child frame the object's name.
    #[serde(rename = "tf2_msgs/msg/TFMessage")]
    Tf,
}

/// The gripper: its joint in `sensor_msgs/msg/JointState`, and how it is commanded.
#[derive(Debug, Clone, PartialEq, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct GripperConfig {
    /// The `sensor_msgs/msg/JointState` topic (default `/joint_states`).
    pub state_topic: Topic,
    /// The gripper's joint among the message's names (default `gripper_joint`).
    pub joint: String,
    /// The joint position when closed, openness 0 (default 0.0).
    pub closed: f64,
    /// The joint position when open, openness 100 (default 0.04, metres).
    pub open: f64,
    /// The command (default `std_msgs/msg/Float64` on `/gripper/command`).
    pub command: GripperCommandConfig,
}

impl GripperConfig {
    /// The command's effort limit (0 for a `Float64` command, which has none).
    fn max_effort(&self) -> f64 {
        self.command.max_effort.unwrap_or(0.0)
    }
}

impl Default for GripperConfig {
    fn default() -> Self {
        Self {
            state_topic: Topic("/joint_states".into()),
            joint: "gripper_joint".into(),
            closed: 0.0,
            open: 0.04,
            command: GripperCommandConfig::default(),
        }
    }
}

/// The gripper command: the target joint position, `closed` … `open`, its message type and
/// topic each the default when left out.
#[derive(Debug, Clone, PartialEq, Default, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct GripperCommandConfig {
    /// The message type (default `std_msgs/msg/Float64`).
    #[serde(rename = "type", default)]
    pub kind: GripperCommandType,
    /// Default `/gripper/command`.
    #[serde(default)]
    pub topic: Option<Topic>,
    /// For a `control_msgs/msg/GripperCommand` only: the effort limit; 0 (the default) for
    /// none.
    #[serde(default)]
    pub max_effort: Option<f64>,
}

/// The gripper command's message type.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, schemars::JsonSchema)]
pub enum GripperCommandType {
    /// The position alone (a position controller's command topic).
    #[default]
    #[serde(rename = "std_msgs/msg/Float64")]
    Float64,
    /// `control_msgs/msg/GripperCommand`: the position and an effort limit.
    #[serde(rename = "control_msgs/msg/GripperCommand")]
    GripperCommand,
}

/// `robot.yaml`. See the module's table for every default.
#[derive(Debug, Clone, PartialEq, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields, default)]
#[schemars(title = "robot.yaml")]
pub struct RobotConfig {
    /// The DDS domain (`ROS_DOMAIN_ID`), 0 … 232.
    pub domain_id: u16,
    /// The frame every pose, transform and twist is in (default `base_link`).
    pub base_frame: String,
    /// Poses older than this, seconds by the stamps, stop the arm (default 0.1).
    pub max_pose_age: f64,
    /// Wall-clock seconds a control cycle waits for the end-effector pose a period on before the
    /// publisher counts as vanished (default 1).
    pub lost_timeout: f64,
    /// Wall-clock seconds within which every topic must have sent its first message (default 30).
    pub connect_timeout: f64,
    /// How objects without an entry under `objects` publish their poses.
    pub poses: PoseDefault,
    /// Per-object pose sources, by the scene's object names.
    pub objects: BTreeMap<String, PoseConfig>,
    /// The end-effector's pose.
    pub end_effector: PoseConfig,
    /// The gripper.
    pub gripper: GripperConfig,
    /// Attribute topics other than `/<object>/<attribute>`: object name, then attribute name;
    /// `none` for an attribute nothing publishes (a topic named `none` is written `/none`).
    pub attributes: BTreeMap<String, BTreeMap<String, Topic>>,
    /// The end-effector velocity command's `geometry_msgs/msg/TwistStamped` topic.
    pub twist_topic: Topic,
    /// A `std_msgs/msg/String` topic naming the object held (empty: none); default: not read.
    pub held: Option<Topic>,
    /// QoS per topic, by the topic's name, each key the default when left out: readers
    /// `best_effort`, `volatile`, depth 10 (they match reliable and best-effort writers alike);
    /// the `/tf_static` reader `reliable`, `transient_local`, depth 100 (as tf2 listens);
    /// writers `reliable`, `volatile`, depth 10 (ROS 2's default).
    pub qos: BTreeMap<String, QosConfig>,
}

impl Default for RobotConfig {
    fn default() -> Self {
        Self {
            domain_id: 0,
            base_frame: "base_link".into(),
            max_pose_age: 0.1,
            lost_timeout: 1.0,
            connect_timeout: 30.0,
            poses: PoseDefault::PoseStamped,
            objects: BTreeMap::new(),
            end_effector: PoseConfig::default(),
            gripper: GripperConfig::default(),
            attributes: BTreeMap::new(),
            twist_topic: Topic("/servo_node/delta_twist_cmds".into()),
            held: None,
            qos: BTreeMap::new(),
        }
    }
}

/// Why `robot.yaml` cannot be used.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RobotConfigError {
    /// The file could not be read.
    #[error("cannot read {}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// The OS's error.
        #[source]
        source: std::io::Error,
    },
    /// The file holds bytes that are not UTF-8.
    #[error("{}:{}:{}: not UTF-8 text (byte {})", path.display(), .at.line, .at.column, .at.offset)]
    NotUtf8 {
        /// The file.
        path: PathBuf,
        /// Where the first invalid byte is.
        at: located_text::NotUtf8,
    },
    /// Not YAML, or not a `robot.yaml` (an unknown key or message type, a wrong value), or
    /// flow collections nested too deep to parse in bounded time.
    #[error("{}:{}:{}: not a valid robot.yaml: {}", path.display(), .error.place.line, .error.place.column, .error.message)]
    Yaml {
        /// The file.
        path: PathBuf,
        /// Where and what.
        error: located_text::YamlError,
    },
    /// A value the types allow but the robot cannot use (an object the scene lacks, a
    /// negative timeout, two objects on one topic).
    #[error("{}:{line}:{column}: {message}", path.display())]
    Invalid {
        /// The file.
        path: PathBuf,
        /// From 1 (0: unknown).
        line: usize,
        /// From 1 (0: unknown).
        column: usize,
        /// What is wrong and what was expected.
        message: String,
    },
}

/// A resolved pose source.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum PoseTopic {
    /// `geometry_msgs/msg/PoseStamped` on `topic`.
    PoseStamped {
        /// The topic.
        topic: String,
    },
    /// `tf2_msgs/msg/TFMessage` on `topic`: frame `child_frame_id`, looked up from
    /// `base_frame` through the TF tree (`/tf`, `/tf_static` and `topic`).
    Tf {
        /// The topic.
        topic: String,
        /// The child frame.
        child_frame_id: String,
    },
}

impl PoseTopic {
    /// The topic it is read from.
    pub fn topic(&self) -> &str {
        match self {
            Self::PoseStamped { topic } | Self::Tf { topic, .. } => topic,
        }
    }

    /// How a message names it: the topic, plus the child frame on a TF topic.
    pub fn describe(&self) -> String {
        match self {
            Self::PoseStamped { topic } => topic.clone(),
            Self::Tf { topic, child_frame_id } => format!("{topic} ({child_frame_id})"),
        }
    }
}

/// One object's pose source.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ObjectTopic {
    /// The scene's name of the object.
    pub name: String,
    /// Where its pose comes from.
    pub source: PoseTopic,
}

/// The kind of an attribute's message: the world description's attribute kind.
pub use world::AttributeKind;

/// One attribute's topic.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AttributeTopic {
    /// The object.
    pub object: String,
    /// The attribute (`lit`).
    pub attribute: String,
    /// Its message type.
    pub kind: AttributeKind,
    /// The topic.
    pub topic: String,
}

/// The gripper command as resolved.
#[derive(Debug, Clone, PartialEq)]
pub enum GripperCommandTopic {
    /// `std_msgs/msg/Float64` on the topic.
    Float64(String),
    /// `control_msgs/msg/GripperCommand` on the topic, with the effort limit.
    GripperCommand(String, f64),
}

/// `robot.yaml` resolved against a scene: every topic the robot reads and writes.
#[derive(Debug, Clone, PartialEq)]
pub struct TopicMap {
    /// The DDS domain.
    pub domain_id: u16,
    /// The frame every pose must be in.
    pub base_frame: String,
    /// Seconds, by the stamps.
    pub max_pose_age: f64,
    /// Wall-clock seconds.
    pub lost_timeout: f64,
    /// Wall-clock seconds.
    pub connect_timeout: f64,
    /// The end-effector's pose.
    pub end_effector: PoseTopic,
    /// Every scene object's pose, in scene order.
    pub objects: Vec<ObjectTopic>,
    /// Every published scene attribute's topic, in scene order.
    pub attributes: Vec<AttributeTopic>,
    /// The scene attributes robot.yaml says nothing publishes, as (object, attribute): not
    /// read, not waited for; perception sees them absent.
    pub unpublished: Vec<(String, String)>,
    /// The gripper's `sensor_msgs/msg/JointState` topic.
    pub gripper_state_topic: String,
    /// The gripper's joint.
    pub gripper_joint: String,
    /// Its position when closed.
    pub gripper_closed: f64,
    /// Its position when open.
    pub gripper_open: f64,
    /// The gripper command.
    pub gripper_command: GripperCommandTopic,
    /// The `geometry_msgs/msg/TwistStamped` topic.
    pub twist_topic: String,
    /// The `std_msgs/msg/String` topic of what is held, if read.
    pub held: Option<String>,
    /// robot.yaml's `qos:` entries, by absolute topic name.
    pub qos: BTreeMap<String, QosConfig>,
}

/// The pose sources one TF topic carries: child frame and source index (0 the end-effector,
/// `1 + i` the scene's object `i`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TfGroup {
    /// The TF topic.
    pub topic: String,
    /// Child frame and pose source index.
    pub frames: Vec<(String, usize)>,
}

impl TopicMap {
    /// Every pose source, the end-effector first (index 0), then the objects in scene order.
    pub fn pose_sources(&self) -> impl Iterator<Item = &PoseTopic> {
        std::iter::once(&self.end_effector).chain(self.objects.iter().map(|o| &o.source))
    }

    /// The `PoseStamped` sources, as (topic, source index).
    pub fn pose_stamped_topics(&self) -> Vec<(&str, usize)> {
        let stamped = self.pose_sources().enumerate().filter_map(|(i, s)| match s {
            PoseTopic::PoseStamped { topic } => Some((topic.as_str(), i)),
            PoseTopic::Tf { .. } => None,
        });
        stamped.collect()
    }

    /// The TF sources, grouped by topic.
    pub fn tf_groups(&self) -> Vec<TfGroup> {
        let mut groups: Vec<TfGroup> = Vec::new();
        for (index, source) in self.pose_sources().enumerate() {
            if let PoseTopic::Tf { topic, child_frame_id } = source {
                let frame = (child_frame_id.clone(), index);
                match groups.iter_mut().find(|g| g.topic == *topic) {
                    Some(g) => g.frames.push(frame),
                    None => groups.push(TfGroup { topic: topic.clone(), frames: vec![frame] }),
                }
            }
        }
        groups
    }

    /// Every TF topic read into the TF tree: `/tf`, `/tf_static`, then any other topic a
    /// `TFMessage` pose names; whether each is static (only `/tf_static`).
    pub fn tf_topics(&self) -> Vec<(String, bool)> {
        let mut topics = vec![(TF_TOPIC.to_string(), false), (TF_STATIC_TOPIC.to_string(), true)];
        for group in self.tf_groups() {
            if !topics.iter().any(|(t, _)| absolute(t) == absolute(&group.topic)) {
                topics.push((group.topic, false));
            }
        }
        topics
    }

    /// The QoS of the reader of `topic`: robot.yaml's `qos:` over the defaults.
    pub fn reader_qos(&self, topic: &str) -> Qos {
        let role = if absolute(topic) == TF_STATIC_TOPIC { Role::StaticTf } else { Role::Reader };
        self.qos_of(topic, role)
    }

    /// The QoS of the writer of `topic` (the twist, the gripper command).
    pub fn writer_qos(&self, topic: &str) -> Qos {
        self.qos_of(topic, Role::Writer)
    }

    fn qos_of(&self, topic: &str, role: Role) -> Qos {
        let default = Qos::default_for(role);
        self.qos.get(&absolute(topic)).map_or(default, |c| default.with(c))
    }

    /// Every topic the robot reads or writes, absolute.
    pub fn topics(&self) -> Vec<String> {
        let mut topics: Vec<String> = self.pose_sources().map(|s| s.topic().to_string()).collect();
        topics.extend(self.tf_topics().into_iter().map(|(t, _)| t));
        topics.extend(self.attributes.iter().map(|a| a.topic.clone()));
        topics.push(self.gripper_state_topic.clone());
        let (GripperCommandTopic::Float64(command)
        | GripperCommandTopic::GripperCommand(command, _)) = &self.gripper_command;
        topics.push(command.clone());
        topics.push(self.twist_topic.clone());
        topics.extend(self.held.clone());
        let mut topics: Vec<String> = topics.iter().map(|t| absolute(t)).collect();
        topics.sort();
        topics.dedup();
        topics
    }

    /// Openness 0 … 100 of a gripper joint position (clamped).
    pub fn openness_of(&self, position: f64) -> f64 {
        let span = self.gripper_open - self.gripper_closed;
        ((position - self.gripper_closed) / span * 100.0).clamp(0.0, 100.0)
    }

    /// The gripper joint position of openness 0 … 100.
    pub fn position_of(&self, openness: f64) -> f64 {
        let span = self.gripper_open - self.gripper_closed;
        self.gripper_closed + openness.clamp(0.0, 100.0) / 100.0 * span
    }
}

impl RobotConfig {
    /// The JSON Schema of `robot.yaml`, from these types; `planner schema robot` prints it.
    pub fn schema() -> serde_json::Value {
        schemars::schema_for!(RobotConfig).to_value()
    }

    /// Reads `path`; errors name its line and column.
    pub fn from_file(path: &Path) -> Result<RobotFile, RobotConfigError> {
        let text = located_text::read(path).map_err(|e| match e {
            located_text::ReadError::Io(source) => {
                RobotConfigError::Read { path: path.to_path_buf(), source }
            }
            located_text::ReadError::NotUtf8(source) => {
                RobotConfigError::NotUtf8 { path: path.to_path_buf(), at: source }
            }
        })?;
        Self::from_yaml(&text, path)
    }

    /// Parses and checks `text`; `path` names it in errors. An empty text is the defaults.
    /// Every value that needs no scene is checked here, so every command reading a robot.yaml
    /// (`run`, `sim serve`, `learn --robot-config`) refuses the same files.
    pub fn from_yaml(text: &str, path: &Path) -> Result<RobotFile, RobotConfigError> {
        let config: Self = if text.trim().lines().all(|l| l.trim_start().starts_with('#')) {
            Self::default()
        } else {
            located_text::from_yaml(text)
                .map_err(|error| RobotConfigError::Yaml { path: path.to_path_buf(), error })?
        };
        let file = RobotFile { config, path: path.to_path_buf(), text: text.to_string() };
        file.check_values()?;
        Ok(file)
    }
}

/// The most a gripper joint position may be, either way (metres or radians, or a driver's raw
/// units such as 0 … 255): beyond it, a value is a typo that would command the gripper there.
pub const MAX_GRIPPER_POSITION: f64 = 1000.0;

/// A `robot.yaml` as read, with its text for the places of errors found after parsing.
#[derive(Debug, Clone)]
pub struct RobotFile {
    /// What it says.
    pub config: RobotConfig,
    path: PathBuf,
    text: String,
}

impl RobotFile {
    /// The defaults, for a domain folder without `robot.yaml`.
    pub fn defaults() -> Self {
        Self { config: RobotConfig::default(), path: "robot.yaml".into(), text: String::new() }
    }

    /// The file's path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// An invalid value, at the place of the last of the keys `key` (the parser's place: the
    /// deepest of them the file gives; 0:0 for the file as a whole or the defaults).
    fn invalid(&self, key: &[&str], message: String) -> RobotConfigError {
        use located_text::Step::{Key, KeyName};
        let last = key.len().saturating_sub(1);
        let path: Vec<located_text::Step<'_>> = key
            .iter()
            .enumerate()
            .map(|(i, k)| if i == last { KeyName(k) } else { Key(k) })
            .collect();
        let place = (!key.is_empty())
            .then(|| located_text::locate(&self.text, &path))
            .flatten()
            .unwrap_or_default();
        RobotConfigError::Invalid {
            path: self.path.clone(),
            line: place.line,
            column: place.column,
            message,
        }
    }

    /// The values that need no scene: the DDS domain, the time bounds, the base frame, the
    /// gripper's joint positions.
    fn check_values(&self) -> Result<(), RobotConfigError> {
        let c = &self.config;
        if c.domain_id > 232 {
            return Err(self.invalid(
                &["domain_id"],
                format!("domain_id {} is past 232, the last DDS domain ROS 2 can use", c.domain_id),
            ));
        }
        for (key, value) in [
            ("max_pose_age", c.max_pose_age),
            ("lost_timeout", c.lost_timeout),
            ("connect_timeout", c.connect_timeout),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(self.invalid(
                    &[key],
                    format!("{key}: {value}, expected a positive number of seconds"),
                ));
            }
        }
        if c.base_frame.is_empty() {
            return Err(self.invalid(&["base_frame"], "base_frame is empty".into()));
        }
        let g = &c.gripper;
        for (key, value) in [("closed", g.closed), ("open", g.open)] {
            if !(value.is_finite() && value.abs() <= MAX_GRIPPER_POSITION) {
                return Err(self.invalid(
                    &["gripper", key],
                    format!(
                        "gripper: {key} {value}, expected a joint position within \
                         ±{MAX_GRIPPER_POSITION}"
                    ),
                ));
            }
        }
        if g.closed == g.open {
            return Err(self.invalid(
                &["gripper"],
                format!(
                    "gripper: closed {} and open {} must be two different joint positions",
                    g.closed, g.open
                ),
            ));
        }
        if g.command.kind == GripperCommandType::Float64 && g.command.max_effort.is_some() {
            return Err(self.invalid(
                &["gripper", "command", "max_effort"],
                "gripper: max_effort is for a control_msgs/msg/GripperCommand command; \
                 std_msgs/msg/Float64 carries the position alone"
                    .into(),
            ));
        }
        let poses =
            std::iter::once((vec!["end_effector"], &c.end_effector, PoseDefault::PoseStamped))
                .chain(c.objects.iter().map(|(n, p)| (vec!["objects", n.as_str()], p, c.poses)));
        for (mut key, p, kind) in poses {
            if p.kind.unwrap_or(kind) == PoseDefault::PoseStamped && p.child_frame_id.is_some() {
                key.push("child_frame_id");
                return Err(self.invalid(
                    &key,
                    format!(
                        "{}: child_frame_id is for a tf2_msgs/msg/TFMessage pose; a \
                         geometry_msgs/msg/PoseStamped is the body's own topic",
                        key[..key.len() - 1].join(".")
                    ),
                ));
            }
        }
        for (topic, qos) in &c.qos {
            if let Err(why) = Topic::try_from(topic.clone()) {
                return Err(self.invalid(&["qos", topic], format!("qos: {why}")));
            }
            if let Some(depth) = qos.depth.filter(|d| !(1..=MAX_DEPTH).contains(d)) {
                return Err(self.invalid(
                    &["qos", topic, "depth"],
                    format!("qos: {topic}: depth {depth}, expected 1 … {MAX_DEPTH} samples"),
                ));
            }
        }
        if !(g.max_effort().is_finite() && g.max_effort() >= 0.0) {
            return Err(self.invalid(
                &["gripper", "command", "max_effort"],
                format!("gripper: max_effort {}, expected a finite effort ≥ 0", g.max_effort()),
            ));
        }
        Ok(())
    }

    /// Every topic of the robot of world `world` (a scene's `sim::Scene::description()`, or any
    /// other description of the same objects): the defaults filled in, object and attribute
    /// names checked against the world, bounds checked, no topic read as two things.
    pub fn resolve(&self, world: &WorldDescription) -> Result<TopicMap, RobotConfigError> {
        let c = &self.config;
        let g = &c.gripper;
        let names: Vec<&str> = world.objects.iter().map(|o| o.name.as_str()).collect();
        for name in c.objects.keys().chain(c.attributes.keys()) {
            if !names.contains(&name.as_str()) {
                let section = if c.objects.contains_key(name) { "objects" } else { "attributes" };
                return Err(self.invalid(
                    &[section, name],
                    format!("`{name}` is not an object of the scene (it has {})", names.join(", ")),
                ));
            }
        }
        let default_topic = |name: &str, suffix: &str, key: &[&str]| {
            Topic::try_from(format!("/{name}/{suffix}")).map(|t| t.0).map_err(|why| {
                self.invalid(key, format!("{why}: give `{name}` a topic of its own in robot.yaml"))
            })
        };
        let pose = |config: Option<&PoseConfig>, kind: PoseDefault, name: &str, key: &[&str]| {
            let given = config.cloned().unwrap_or_default();
            // The default topic is checked only when it is the one used.
            let stamped = match (given.kind.unwrap_or(kind), &given.topic) {
                (PoseDefault::PoseStamped, None) => default_topic(name, "pose", key)?,
                _ => String::new(),
            };
            Ok(given.source(kind, name, stamped))
        };
        let end_effector = pose(
            Some(&c.end_effector),
            PoseDefault::PoseStamped,
            "end_effector",
            &["end_effector"],
        )?;
        let mut objects = Vec::new();
        for name in &names {
            let source = pose(c.objects.get(*name), c.poses, name, &["objects", name])?;
            objects.push(ObjectTopic { name: name.to_string(), source });
        }
        let mut attributes = Vec::new();
        let mut unpublished = Vec::new();
        for (object, name) in world.objects.iter().zip(&names) {
            let given = c.attributes.get(*name);
            for (attribute, kind) in &object.attributes {
                let kind = *kind;
                let topic = match given.and_then(|g| g.get(attribute)) {
                    Some(t) if t.0 == NOT_PUBLISHED => {
                        unpublished.push((name.to_string(), attribute.to_string()));
                        continue;
                    }
                    Some(t) => t.0.clone(),
                    None => default_topic(name, attribute, &["attributes", name])?,
                };
                attributes.push(AttributeTopic {
                    object: name.to_string(),
                    attribute: attribute.to_string(),
                    kind,
                    topic,
                });
            }
            for attribute in given.into_iter().flat_map(|g| g.keys()) {
                if !object.attributes.iter().any(|(a, _)| a == attribute) {
                    let has: Vec<&str> =
                        object.attributes.iter().map(|(a, _)| a.as_str()).collect();
                    return Err(self.invalid(
                        &["attributes", name, attribute],
                        format!(
                            "`{name}` has no attribute `{attribute}` in the scene (it has: {})",
                            if has.is_empty() { "none".to_string() } else { has.join(", ") }
                        ),
                    ));
                }
            }
        }
        let command_topic =
            g.command.topic.as_ref().map_or("/gripper/command".into(), |t| t.0.clone());
        let gripper_command = match g.command.kind {
            GripperCommandType::Float64 => GripperCommandTopic::Float64(command_topic),
            GripperCommandType::GripperCommand => {
                GripperCommandTopic::GripperCommand(command_topic, g.max_effort())
            }
        };
        let map = TopicMap {
            domain_id: c.domain_id,
            base_frame: c.base_frame.clone(),
            max_pose_age: c.max_pose_age,
            lost_timeout: c.lost_timeout,
            connect_timeout: c.connect_timeout,
            end_effector,
            objects,
            attributes,
            unpublished,
            gripper_state_topic: g.state_topic.0.clone(),
            gripper_joint: g.joint.clone(),
            gripper_closed: g.closed,
            gripper_open: g.open,
            gripper_command,
            twist_topic: c.twist_topic.0.clone(),
            held: c.held.as_ref().map(|t| t.0.clone()),
            qos: c.qos.iter().map(|(t, q)| (absolute(t), *q)).collect(),
        };
        self.check_unique(&map)?;
        let topics = map.topics();
        for topic in c.qos.keys() {
            if !topics.contains(&absolute(topic)) {
                return Err(self.invalid(
                    &["qos", topic],
                    format!(
                        "qos: {topic} is no topic of this robot (it reads and writes {})",
                        topics.join(", ")
                    ),
                ));
            }
        }
        Ok(map)
    }

    /// No topic carries two things: a `PoseStamped` topic is one body's, each other topic has
    /// one type; TF topics carry many frames, each child frame one body's.
    fn check_unique(&self, map: &TopicMap) -> Result<(), RobotConfigError> {
        let mut uses: BTreeMap<String, (String, &'static str)> = BTreeMap::new();
        let mut frames: BTreeMap<(String, String), String> = BTreeMap::new();
        let poses = std::iter::once(("the end-effector".to_string(), &map.end_effector))
            .chain(map.objects.iter().map(|o| (format!("`{}`", o.name), &o.source)));
        let mut claim =
            |topic: &str, what: String, kind: &'static str| -> Result<(), RobotConfigError> {
                match uses.get(topic) {
                    Some((other, other_kind)) if kind != "tf" || *other_kind != "tf" => Err(self
                        .invalid(&[], format!("{topic} is the topic of both {other} and {what}"))),
                    _ => {
                        uses.insert(topic.to_string(), (what, kind));
                        Ok(())
                    }
                }
            };
        for topic in [TF_TOPIC, TF_STATIC_TOPIC] {
            claim(topic, "the TF tree".into(), "tf")?;
        }
        for (what, source) in poses {
            match source {
                PoseTopic::PoseStamped { topic } => claim(topic, what, "pose")?,
                PoseTopic::Tf { topic, child_frame_id } => {
                    let key = (topic.clone(), child_frame_id.clone());
                    if let Some(other) = frames.insert(key, what.clone()) {
                        return Err(self.invalid(&[], format!(
                            "{topic}: the frame `{child_frame_id}` is the pose of both {other} and {what}"
                        )));
                    }
                    claim(topic, what, "tf")?;
                }
            }
        }
        for a in &map.attributes {
            claim(&a.topic, format!("`{}`'s {}", a.object, a.attribute), "attribute")?;
        }
        claim(&map.gripper_state_topic, "the gripper's state".into(), "joint state")?;
        let command = match &map.gripper_command {
            GripperCommandTopic::Float64(t) | GripperCommandTopic::GripperCommand(t, _) => t,
        };
        claim(command, "the gripper command".into(), "gripper command")?;
        claim(&map.twist_topic, "the twist command".into(), "twist")?;
        if let Some(held) = &map.held {
            claim(held, "what is held".into(), "held")?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kitchen() -> WorldDescription {
        sim::Scene::from_yaml_file("../domains/kitchen/scene.yaml").unwrap().description()
    }

    fn map(text: &str) -> TopicMap {
        RobotConfig::from_yaml(text, "robot.yaml".as_ref()).unwrap().resolve(&kitchen()).unwrap()
    }

    fn refused(text: &str) -> String {
        let file = RobotConfig::from_yaml(text, "robot.yaml".as_ref());
        file.and_then(|f| f.resolve(&kitchen())).expect_err(text).to_string()
    }

    fn pose_of<'m>(map: &'m TopicMap, name: &str) -> &'m PoseTopic {
        &map.objects.iter().find(|o| o.name == name).unwrap().source
    }

    #[test]
    fn a_topic_alone_keeps_the_default_type() {
        let m = map("end_effector: {topic: /tool0/pose}\n");
        assert_eq!(m.end_effector, PoseTopic::PoseStamped { topic: "/tool0/pose".into() });
        let m = map("objects:\n  croissant: {topic: /mocap/croissant}\n");
        let expected = PoseTopic::PoseStamped { topic: "/mocap/croissant".into() };
        assert_eq!(*pose_of(&m, "croissant"), expected);
        // An object's entry without a type takes `poses`, as objects without an entry do.
        let m = map("poses: tf2_msgs/msg/TFMessage\nobjects:\n  croissant: {child_frame_id: c1}\n");
        let expected = PoseTopic::Tf { topic: "/tf".into(), child_frame_id: "c1".into() };
        assert_eq!(*pose_of(&m, "croissant"), expected);
        let m = map("end_effector: {type: tf2_msgs/msg/TFMessage}\n");
        let expected = PoseTopic::Tf { topic: "/tf".into(), child_frame_id: "end_effector".into() };
        assert_eq!(m.end_effector, expected);
    }

    #[test]
    fn a_gripper_command_topic_alone_keeps_the_float64_type() {
        let m = map("gripper:\n  command: {topic: /hand/position}\n");
        assert_eq!(m.gripper_command, GripperCommandTopic::Float64("/hand/position".into()));
        let m =
            map("gripper:\n  command: {type: control_msgs/msg/GripperCommand, max_effort: 5}\n");
        let expected = GripperCommandTopic::GripperCommand("/gripper/command".into(), 5.0);
        assert_eq!(m.gripper_command, expected);
    }

    #[test]
    fn what_belongs_to_the_other_type_is_refused_at_its_place() {
        let e = refused("end_effector:\n  topic: /tool0/pose\n  child_frame_id: tool0\n");
        assert!(e.starts_with("robot.yaml:3:3: end_effector: child_frame_id is for a tf2"), "{e}");
        let e = refused("objects:\n  pan:\n    child_frame_id: pan\n");
        assert!(e.starts_with("robot.yaml:3:5: objects.pan: child_frame_id"), "{e}");
        let e = refused("gripper:\n  command:\n    max_effort: 2\n");
        assert!(e.starts_with("robot.yaml:3:5: gripper: max_effort is for a control_msgs"), "{e}");
        let e = refused("end_effector: {type: geometry_msgs/msg/Pose}\n");
        assert!(
            e.starts_with(
                "robot.yaml:1:22: not a valid robot.yaml: end_effector.type: unknown variant"
            ),
            "{e}"
        );
        let e = refused("gripper:\n  command: {topic: /a, colour: red}\n");
        assert!(e.contains("robot.yaml:2:") && e.contains("unknown field `colour`"), "{e}");
    }

    #[test]
    fn an_attribute_none_publishes_is_left_out_and_a_topic_named_none_is_written_absolute() {
        let m = map("attributes:\n  button: {pressed: none}\n");
        assert_eq!(m.unpublished, [("button".to_string(), "pressed".to_string())]);
        assert!(!m.attributes.iter().any(|a| a.object == "button"), "{:?}", m.attributes);
        assert!(m.attributes.iter().any(|a| a.topic == "/stove4/lit"));
        let m = map("attributes:\n  button: {pressed: /none}\n");
        assert!(m.unpublished.is_empty());
        assert!(m.attributes.iter().any(|a| a.topic == "/none"));
        // A value left out is YAML's null: still refused, at its place.
        let e = refused("attributes:\n  button:\n    pressed:\n");
        assert!(e.contains("robot.yaml:3:") && e.contains("a ROS 2 topic name"), "{e}");
    }

    #[test]
    fn qos_defaults_match_every_writer_and_an_entry_changes_only_what_it_gives() {
        use crate::qos::{Durability, Qos, Reliability, Role};
        let m = map("qos:\n  /croissant/pose: {reliability: reliable}\n  tf_static: {depth: 5}\n");
        let reader = Qos::default_for(Role::Reader);
        assert_eq!(m.reader_qos("/pan/pose"), reader);
        assert_eq!(reader.reliability, Reliability::BestEffort);
        let croissant = m.reader_qos("/croissant/pose");
        assert_eq!(croissant, Qos { reliability: Reliability::Reliable, ..reader });
        // A relative name is the same topic.
        let tf_static = m.reader_qos("/tf_static");
        assert_eq!(tf_static.durability, Durability::TransientLocal);
        assert_eq!((tf_static.reliability, tf_static.depth), (Reliability::Reliable, 5));
        assert_eq!(m.writer_qos(&m.twist_topic), Qos::default_for(Role::Writer));
    }

    #[test]
    fn bad_qos_values_are_refused_at_their_place() {
        let e = refused("qos:\n  /croissant/pose: {reliability: sometimes}\n");
        assert!(e.starts_with("robot.yaml:2:34: not a valid robot.yaml"), "{e}");
        assert!(e.contains("unknown variant `sometimes`"), "{e}");
        let e = refused("qos:\n  /croissant/pose:\n    depth: 0\n");
        assert!(e.starts_with("robot.yaml:3:5: qos: /croissant/pose: depth 0, expected 1"), "{e}");
        let e = refused("qos:\n  /croissant/pose: {durability: transient_local, colour: red}\n");
        assert!(e.contains("robot.yaml:2:") && e.contains("unknown field `colour`"), "{e}");
        let e = refused("qos:\n  /bagel/pose: {depth: 3}\n");
        assert!(e.starts_with("robot.yaml:2:3: qos: /bagel/pose is no topic of this robot"), "{e}");
        let e = refused("qos:\n  /9lives: {depth: 3}\n");
        assert!(e.starts_with("robot.yaml:2:3: qos: `/9lives` is not a ROS 2 topic name"), "{e}");
    }

    #[test]
    fn the_tf_topics_are_always_read_and_no_pose_may_take_them() {
        let m = map("objects:\n  croissant: {type: tf2_msgs/msg/TFMessage, topic: /mocap/tf}\n");
        let topics = m.tf_topics();
        assert_eq!(topics[..2], [("/tf".to_string(), false), ("/tf_static".to_string(), true)]);
        assert_eq!(topics[2], ("/mocap/tf".to_string(), false));
        let e = refused("objects:\n  croissant: {topic: /tf_static}\n");
        assert!(e.contains("/tf_static is the topic of both the TF tree and `croissant`"), "{e}");
    }
}
