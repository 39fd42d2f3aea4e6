//! `sensor_msgs`: joint states, where a gripper reports its opening.

use serde::{Deserialize, Serialize};

use super::message;
use super::std_msgs::Header;

/// `sensor_msgs/msg/JointState`: per named joint, position, velocity and effort (each list empty
/// or as long as `name`).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct JointState {
    /// When.
    pub header: Header,
    /// The joints' names.
    pub name: Vec<String>,
    /// Positions, radians or metres.
    pub position: Vec<f64>,
    /// Velocities.
    pub velocity: Vec<f64>,
    /// Efforts.
    pub effort: Vec<f64>,
}
message!("sensor_msgs", JointState);
