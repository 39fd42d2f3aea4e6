//! `std_msgs`: the header of stamped messages, and the one-value messages ROSPlan-style sensing
//! publishes per attribute (`/stove4/lit`, `/croissant/temperature`).

use serde::{Deserialize, Serialize};

use super::builtin_interfaces::Time;
use super::message;

/// `std_msgs/msg/Header`: when, and in which frame.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Header {
    /// The time of the data.
    pub stamp: Time,
    /// The frame the data is in (`base_link`).
    pub frame_id: std::string::String,
}
message!("std_msgs", Header);

/// `std_msgs/msg/Bool`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Bool {
    /// The value.
    pub data: bool,
}
message!("std_msgs", Bool);

/// `std_msgs/msg/String`.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct String {
    /// The text.
    pub data: std::string::String,
}
message!("std_msgs", String);

/// `std_msgs/msg/Float64`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Float64 {
    /// The value.
    pub data: f64,
}
message!("std_msgs", Float64);
