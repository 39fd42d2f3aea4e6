//! `tf2_msgs`: what `/tf` carries.

use serde::{Deserialize, Serialize};

use super::geometry_msgs::TransformStamped;
use super::message;

/// `tf2_msgs/msg/TFMessage`: a batch of transforms.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TFMessage {
    /// The transforms.
    pub transforms: Vec<TransformStamped>,
}
message!("tf2_msgs", TFMessage);
