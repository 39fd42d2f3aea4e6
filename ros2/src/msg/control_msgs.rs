//! `control_msgs`: the gripper command (the `command` of the `GripperCommand` action's goal).

use serde::{Deserialize, Serialize};

use super::message;

/// `control_msgs/msg/GripperCommand`: drive the gripper to `position` with at most
/// `max_effort`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct GripperCommand {
    /// The target opening, metres between the fingers.
    pub position: f64,
    /// The effort limit (0 or negative: none).
    pub max_effort: f64,
}
message!("control_msgs", GripperCommand);
