//! Demonstrations from ROS 2 bags: a rosbag2 file in MCAP storage (`ros2 bag record -s mcap`,
//! CDR messages) read as a [`skills::Demonstration`], through the topic map of `robot.yaml`, so
//! that kinesthetic teaching recorded on the robot becomes a skill.
//!
//! The roles of the bag's topics:
//! - the end-effector pose, as `robot.yaml` gives it (default `geometry_msgs/msg/PoseStamped` on
//!   `/end_effector/pose`): one sample per message, its stamp the sample's time (from the first);
//! - the gripper's `sensor_msgs/msg/JointState` joint, mapped to openness 0 … 100;
//! - the objects: those under `objects:` in `robot.yaml`, and every `PoseStamped` topic
//!   `/<name>/pose` (or, with `poses: tf2_msgs/msg/TFMessage`, every child frame of `base_frame`
//!   on `/tf`), named `<name>`;
//! - the high-level states: every `std_msgs/msg/Bool` and `std_msgs/msg/String` topic, named by
//!   its last token (`/croissant/grasped` is the state `grasped`; `true`/`false` for a Bool).
//!
//! Other topics (commands, images) are ignored. Samples start once every object, the gripper and
//! every state have been heard from. Every pose must be in `base_frame` and finite; each error
//! names the bag, the message's index and topic.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use mcap::records::Record;
use skills::{Demonstration, demonstration::Sample};

type Vector3 = nalgebra::Vector3<f64>;

use crate::msg::geometry_msgs::{PoseStamped, Quaternion};
use crate::msg::sensor_msgs::JointState;
use crate::msg::std_msgs;
use crate::msg::tf2_msgs::TFMessage;
use crate::robot_config::{PoseDefault, PoseTopic, RobotConfig};
use crate::{
    cdr::{Message, decode},
    error::CdrError,
};

/// Why a bag is not a demonstration.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum BagError {
    /// The file could not be read as MCAP.
    #[error("{}: not a readable MCAP file", path.display())]
    Read {
        /// The bag.
        path: PathBuf,
        /// The bounded reader's error.
        #[source]
        source: skills::Error,
    },
    /// A message does not decode as its channel's type.
    #[error("{}: message {index} on {topic}", path.display())]
    Decode {
        /// The bag.
        path: PathBuf,
        /// The message's index in the file, from 1.
        index: usize,
        /// Its topic.
        topic: String,
        /// The CDR decoder's error.
        #[source]
        source: CdrError,
    },
    /// A message decodes but cannot be used, or the bag lacks a topic it needs.
    #[error("{}: {what}", path.display())]
    Invalid {
        /// The bag.
        path: PathBuf,
        /// What is wrong, with the message and topic.
        what: String,
    },
    /// The samples do not make a demonstration (too few, values out of range).
    #[error("{}: not a demonstration", path.display())]
    Demonstration {
        /// The bag.
        path: PathBuf,
        /// The demonstration's own check.
        #[source]
        source: skills::Error,
    },
}

/// What one channel carries.
#[derive(Debug, Clone)]
enum Role {
    EndEffector,
    Object(String),
    /// TF: child frames of `base_frame` as objects (except the end-effector's frame).
    Tf {
        end_effector: Option<String>,
        all: bool,
        named: BTreeMap<String, String>,
    },
    Gripper,
    State(String, bool),
}

struct Reading<'a> {
    path: &'a Path,
    config: &'a RobotConfig,
    objects: BTreeMap<String, Vector3>,
    expected_objects: Vec<String>,
    openness: Option<f64>,
    states: BTreeMap<String, String>,
    expected_states: Vec<String>,
    samples: Vec<Sample>,
    start: Option<f64>,
    /// The stamp of the last sample, seconds.
    previous_stamp: Option<f64>,
}

impl Reading<'_> {
    fn invalid(&self, index: usize, topic: &str, why: String) -> BagError {
        BagError::Invalid {
            path: self.path.to_path_buf(),
            what: format!("message {index} on {topic}: {why}"),
        }
    }

    fn position(
        &self,
        index: usize,
        topic: &str,
        frame_id: &str,
        p: [f64; 3],
        q: &Quaternion,
    ) -> Result<Vector3, BagError> {
        if frame_id != self.config.base_frame {
            let base = &self.config.base_frame;
            return Err(self.invalid(
                index,
                topic,
                format!("frame id `{frame_id}`, expected `{base}`"),
            ));
        }
        if !p.iter().chain(&[q.x, q.y, q.z, q.w]).all(|v| v.is_finite()) {
            return Err(self.invalid(index, topic, format!("a pose that is not finite: {p:?}")));
        }
        Ok(Vector3::new(p[0], p[1], p[2]))
    }

    /// A sample at the end-effector's pose (message `index` on `topic`), once everything has
    /// been heard from. It passes the check every demonstration reader makes of a sample
    /// ([`Sample::check`]) with its stamp as it is, before the stamps are counted from the
    /// first: a negative or backward stamp is refused here, at its message.
    fn sample(
        &mut self,
        index: usize,
        topic: &str,
        stamp: f64,
        end_effector: Vector3,
    ) -> Result<(), BagError> {
        let Some(openness) = self.openness else { return Ok(()) };
        let complete = self.expected_objects.iter().all(|o| self.objects.contains_key(o))
            && self.expected_states.iter().all(|s| self.states.contains_key(s));
        if !complete {
            return Ok(());
        }
        let mut sample = Sample {
            t: stamp,
            end_effector,
            openness,
            objects: self.objects.clone(),
            states: self.states.clone(),
        };
        sample.check(self.previous_stamp).map_err(|why| {
            self.invalid(index, topic, format!("sample {}: {why}", self.samples.len()))
        })?;
        self.previous_stamp = Some(stamp);
        let start = *self.start.get_or_insert(stamp);
        sample.t = stamp - start;
        self.samples.push(sample);
        Ok(())
    }
}

fn decoded<M: Message>(path: &Path, index: usize, topic: &str, data: &[u8]) -> Result<M, BagError> {
    decode(data).map_err(|source| BagError::Decode {
        path: path.to_path_buf(),
        index,
        topic: topic.to_string(),
        source,
    })
}

/// The roles of a bag's channels under `config`.
fn roles(
    config: &RobotConfig,
    channels: &BTreeMap<u16, (String, String)>,
) -> Result<BTreeMap<u16, Role>, String> {
    let split = |source: PoseTopic| match source {
        PoseTopic::PoseStamped { topic } => (topic, None),
        PoseTopic::Tf { topic, child_frame_id } => (topic, Some(child_frame_id)),
    };
    let (ee_topic, ee_child) = split(config.end_effector.source(
        PoseDefault::PoseStamped,
        "end_effector",
        "/end_effector/pose".into(),
    ));
    let mut named_tf: BTreeMap<String, BTreeMap<String, String>> = BTreeMap::new();
    let mut named_pose: BTreeMap<String, String> = BTreeMap::new();
    for (name, source) in &config.objects {
        match split(source.source(config.poses, name, format!("/{name}/pose"))) {
            (topic, None) => {
                named_pose.insert(topic, name.clone());
            }
            (topic, Some(child)) => {
                named_tf.entry(topic).or_default().insert(child, name.clone());
            }
        }
    }
    let mut roles = BTreeMap::new();
    let mut state_topics: BTreeMap<String, String> = BTreeMap::new();
    for (&id, (topic, ros_type)) in channels {
        let role = match ros_type.as_str() {
            "geometry_msgs/msg/PoseStamped" if *topic == ee_topic && ee_child.is_none() => {
                Some(Role::EndEffector)
            }
            "geometry_msgs/msg/PoseStamped" => named_pose
                .get(topic)
                .cloned()
                .or_else(|| {
                    let name = topic.strip_prefix('/')?.strip_suffix("/pose")?;
                    (config.poses == PoseDefault::PoseStamped && !name.contains('/'))
                        .then(|| name.to_string())
                })
                .map(Role::Object),
            "tf2_msgs/msg/TFMessage" => {
                let end_effector = ee_child.clone().filter(|_| *topic == ee_topic);
                let all = config.poses == PoseDefault::Tf && topic == "/tf";
                let named = named_tf.get(topic).cloned().unwrap_or_default();
                (end_effector.is_some() || all || !named.is_empty()).then_some(Role::Tf {
                    end_effector,
                    all,
                    named,
                })
            }
            "sensor_msgs/msg/JointState" if topic == config.gripper.state_topic.as_str() => {
                Some(Role::Gripper)
            }
            "std_msgs/msg/Bool" | "std_msgs/msg/String"
                if config.held.as_ref().is_none_or(|h| h.as_str() != topic) =>
            {
                let name = topic.rsplit('/').next().unwrap_or(topic).to_string();
                if let Some(other) = state_topics.insert(name.clone(), topic.clone()) {
                    return Err(format!("{other} and {topic} both name the state `{name}`"));
                }
                Some(Role::State(name, ros_type == "std_msgs/msg/Bool"))
            }
            _ => None,
        };
        if let Some(role) = role {
            roles.insert(id, role);
        }
    }
    if ee_child.is_none() && !roles.values().any(|r| matches!(r, Role::EndEffector)) {
        return Err(format!(
            "no geometry_msgs/msg/PoseStamped channel {ee_topic} (the end-effector)"
        ));
    }
    if !roles.values().any(|r| matches!(r, Role::Gripper)) {
        return Err(format!(
            "no sensor_msgs/msg/JointState channel {} (the gripper)",
            config.gripper.state_topic.as_str()
        ));
    }
    Ok(roles)
}

/// The demonstration of `effect` in the rosbag2 MCAP file `path`, read through `config`.
pub fn read_bag(
    path: &Path,
    config: &RobotConfig,
    effect: &str,
) -> Result<Demonstration, BagError> {
    let bytes = std::fs::read(path).map_err(|e| BagError::Read {
        path: path.to_path_buf(),
        source: skills::Error::Io { path: path.to_path_buf(), source: e },
    })?;
    let records = skills::mcap_bounds::bounded_records(&bytes, path)
        .map_err(|source| BagError::Read { path: path.to_path_buf(), source })?;
    let mut schemas: BTreeMap<u16, String> = BTreeMap::new();
    let mut channels: BTreeMap<u16, (String, String)> = BTreeMap::new();
    let mut messages = Vec::new();
    for record in records {
        match record {
            Record::Schema { header, .. } => {
                schemas.insert(header.id, header.name);
            }
            Record::Channel(c) if c.message_encoding == "cdr" => {
                let ros_type = schemas.get(&c.schema_id).cloned().unwrap_or_default();
                channels.insert(c.id, (c.topic, ros_type));
            }
            Record::Message { header, data } => {
                messages.push((header.log_time, header.channel_id, data))
            }
            _ => {}
        }
    }
    let invalid = |what: String| BagError::Invalid { path: path.to_path_buf(), what };
    let roles = roles(config, &channels).map_err(invalid)?;
    // Sorted by log time (stable: a bag's order within one instant is kept).
    messages.sort_by_key(|m| m.0);
    let mut expected_objects: Vec<String> = Vec::new();
    let mut expected_states: Vec<String> = Vec::new();
    for role in roles.values() {
        match role {
            Role::Object(name) => expected_objects.push(name.clone()),
            Role::Tf { named, .. } => expected_objects.extend(named.values().cloned()),
            Role::State(name, _) => expected_states.push(name.clone()),
            _ => {}
        }
    }
    let mut reading = Reading {
        path,
        config,
        objects: BTreeMap::new(),
        expected_objects,
        openness: None,
        states: BTreeMap::new(),
        expected_states,
        samples: Vec::new(),
        start: None,
        previous_stamp: None,
    };
    let span = config.gripper.open - config.gripper.closed;
    for (i, (_, channel, data)) in messages.iter().enumerate() {
        let index = i + 1;
        let (Some(role), Some((topic, _))) = (roles.get(channel), channels.get(channel)) else {
            continue;
        };
        match role {
            Role::EndEffector | Role::Object(_) => {
                let m: PoseStamped = decoded(path, index, topic, data)?;
                let p = m.pose.position;
                let at = reading.position(
                    index,
                    topic,
                    &m.header.frame_id,
                    [p.x, p.y, p.z],
                    &m.pose.orientation,
                )?;
                match role {
                    Role::Object(name) => {
                        reading.objects.insert(name.clone(), at);
                    }
                    _ => reading.sample(index, topic, m.header.stamp.seconds(), at)?,
                }
            }
            Role::Tf { end_effector, all, named } => {
                let m: TFMessage = decoded(path, index, topic, data)?;
                for t in &m.transforms {
                    let child = &t.child_frame_id;
                    let is_ee = end_effector.as_ref() == Some(child);
                    let object = named
                        .get(child)
                        .cloned()
                        .or_else(|| (*all && !is_ee).then(|| child.clone()));
                    if !is_ee && object.is_none() {
                        continue;
                    }
                    let v = &t.transform.translation;
                    let at = reading.position(
                        index,
                        topic,
                        &t.header.frame_id,
                        [v.x, v.y, v.z],
                        &t.transform.rotation,
                    )?;
                    match object {
                        Some(name) => {
                            if *all && !reading.expected_objects.contains(&name) {
                                reading.expected_objects.push(name.clone());
                            }
                            reading.objects.insert(name, at);
                        }
                        None => reading.sample(index, topic, t.header.stamp.seconds(), at)?,
                    }
                }
            }
            Role::Gripper => {
                let m: JointState = decoded(path, index, topic, data)?;
                let joint = &config.gripper.joint;
                let Some(k) = m.name.iter().position(|n| n == joint) else { continue };
                let position = m.position.get(k).copied().filter(|p| p.is_finite());
                let Some(position) = position else {
                    return Err(reading.invalid(
                        index,
                        topic,
                        format!("joint `{joint}` has no finite position"),
                    ));
                };
                // A joint reads a hair past its limits (1% of the span) as at them; farther,
                // the openness is kept as it is, for the sample check to refuse: `closed` and
                // `open` in robot.yaml do not fit this gripper.
                let openness = (position - config.gripper.closed) / span * 100.0;
                reading.openness = Some(if (-1.0..=101.0).contains(&openness) {
                    openness.clamp(0.0, 100.0)
                } else {
                    openness
                });
            }
            Role::State(name, true) => {
                let m: std_msgs::Bool = decoded(path, index, topic, data)?;
                reading.states.insert(name.clone(), m.data.to_string());
            }
            Role::State(name, false) => {
                let m: std_msgs::String = decoded(path, index, topic, data)?;
                reading.states.insert(name.clone(), m.data);
            }
        }
    }
    let origin = path.display().to_string();
    Demonstration::new(effect, reading.samples, origin)
        .map_err(|source| BagError::Demonstration { path: path.to_path_buf(), source })
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)] // a failed setup is the test's failure

    use super::*;
    use crate::cdr::encode;
    use crate::msg::builtin_interfaces::Time;
    use crate::msg::geometry_msgs::{Point, Pose};
    use crate::msg::std_msgs::Header;

    fn header(sec: i32, nanosec: u32) -> Header {
        Header { stamp: Time { sec, nanosec }, frame_id: "base_link".into() }
    }

    /// A rosbag2 MCAP of end-effector poses stamped `stamps` (seconds, nanoseconds), each after
    /// a gripper joint at `joint`, with log times in the order written (as `ros2 bag record`
    /// logs on receipt, whatever the stamps say).
    fn bag(stamps: &[(i32, u32)], joint: f64) -> Vec<u8> {
        let mut writer = mcap::Writer::new(std::io::Cursor::new(Vec::new())).unwrap();
        let mut channel = |topic: &str, ros_type: &str| {
            let schema = writer.add_schema(ros_type, "ros2msg", b"").unwrap();
            writer.add_channel(schema, topic, "cdr", &BTreeMap::new()).unwrap()
        };
        let pose_channel = channel("/end_effector/pose", "geometry_msgs/msg/PoseStamped");
        let joint_channel = channel("/joint_states", "sensor_msgs/msg/JointState");
        let mut log_time = 1_000_000_000;
        let mut write = |writer: &mut mcap::Writer<_>, channel_id, data: Vec<u8>| {
            log_time += 1_000_000;
            let header =
                mcap::records::MessageHeader { channel_id, sequence: 0, log_time, publish_time: 0 };
            writer.write_to_known_channel(&header, &data).unwrap();
        };
        for (k, &(sec, nanosec)) in stamps.iter().enumerate() {
            let state = JointState {
                header: header(sec, nanosec),
                name: vec!["gripper_joint".into()],
                position: vec![joint],
                velocity: vec![],
                effort: vec![],
            };
            write(&mut writer, joint_channel, encode(&state).unwrap());
            let pose = PoseStamped {
                header: header(sec, nanosec),
                pose: Pose {
                    position: Point { x: 0.4 + 0.01 * k as f64, y: 0.0, z: 0.2 },
                    orientation: Quaternion { x: 0.0, y: 0.0, z: 0.0, w: 1.0 },
                },
            };
            write(&mut writer, pose_channel, encode(&pose).unwrap());
        }
        writer.finish().unwrap();
        writer.into_inner().into_inner()
    }

    fn read(bytes: &[u8]) -> Result<Demonstration, BagError> {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("demo.mcap");
        std::fs::write(&path, bytes).unwrap();
        read_bag(&path, &RobotConfig::default(), "moved")
    }

    /// The rosbag reader refuses what the CSV and project MCAP readers refuse, by the one sample
    /// check ([`Sample::check`]), naming the message: a stamp that goes back, a negative stamp,
    /// an openness a gripper cannot have.
    #[test]
    fn a_bag_passes_the_sample_check_every_demo_reader_makes() {
        let good = [(5, 0), (5, 20_000_000), (5, 40_000_000)];
        let demo = read(&bag(&good, 0.02)).unwrap();
        assert_eq!(demo.samples.len(), 3);
        assert!((demo.samples[1].t - 0.02).abs() < 1e-9 && demo.samples[0].openness == 50.0);
        // A joint a hair past its open limit reads as open.
        assert_eq!(read(&bag(&good, 0.0402)).unwrap().samples[0].openness, 100.0);

        let backwards = [(5, 0), (5, 40_000_000), (5, 20_000_000)];
        let err = read(&bag(&backwards, 0.02)).unwrap_err().to_string();
        assert!(
            err.contains("message 6 on /end_effector/pose: sample 2: time goes backwards"),
            "{err}"
        );
        let negative = [(-3, 0), (-3, 20_000_000)];
        let err = read(&bag(&negative, 0.02)).unwrap_err().to_string();
        assert!(err.contains("sample 0: time -3 s is negative"), "{err}");
        let err = read(&bag(&good, 4e8)).unwrap_err().to_string();
        assert!(err.contains("sample 0: openness 1000000000000 is not in [0, 100]"), "{err}");
    }
}
