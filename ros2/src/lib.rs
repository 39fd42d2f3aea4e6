//! ROS 2 for the planner, kept out of the core crates so that a user who never touches ROS
//! compiles no DDS. The messages: the standard types the robot interface reads and writes
//! (poses, transforms, twists, joint states, ROSPlan-style attribute topics, gripper commands),
//! with their ROS 2 names and their CDR encoding as ROS 2 puts them on the wire (XCDR1,
//! little-endian, after the 4-byte encapsulation header). `robot.yaml` ([`RobotConfig`], resolved
//! against a scene into a [`TopicMap`]) says which topics carry the world; [`bag::read_bag`] reads a
//! rosbag2 MCAP recording through it as a demonstration; [`tf_tree`] composes `/tf` and
//! `/tf_static` so poses in any linked frame are placed in the base frame, and [`qos`] gives each
//! topic's reliability, durability and depth. With the `dds` feature, [`dds`] carries
//! the messages over RTPS (rustdds), [`Ros2Robot`] is an `executor::Robot` on those topics and
//! [`SimServer`] serves the simulator on them.
//!
//! ```
//! use planner_ros2::{cdr::{Message, decode, encode}};
//! use planner_ros2::msg::geometry_msgs::{Twist, TwistStamped, Vector3};
//! use planner_ros2::msg::std_msgs::Header;
//!
//! // A zero twist, as the executor sends it to stop the arm.
//! let stop = TwistStamped { header: Header::default(), twist: Twist::default() };
//! let bytes = encode(&stop)?;
//! assert_eq!(&bytes[..4], &[0x00, 0x01, 0x00, 0x00]); // CDR_LE
//! assert_eq!(decode::<TwistStamped>(&bytes)?, stop);
//! assert_eq!(TwistStamped::DDS_TYPE, "geometry_msgs::msg::dds_::TwistStamped_");
//! // Hostile bytes give a typed error, never a panic.
//! assert!(decode::<TwistStamped>(&bytes[..bytes.len() - 1]).is_err());
//! # let _ = Vector3::default();
//! # Ok::<(), planner_ros2::error::CdrError>(())
//! ```

#![warn(missing_docs)]

pub mod bag;
pub mod cdr;
#[cfg(feature = "dds")]
pub mod dds;
pub mod error;
pub mod msg;
pub mod orientation_hold;
pub mod qos;
#[cfg(feature = "dds")]
mod robot;
pub mod robot_config;
#[cfg(feature = "dds")]
pub mod serve;
pub mod tf_tree;
pub mod topic;

#[cfg(feature = "dds")]
pub use robot::Ros2Robot;
pub use robot_config::{RobotConfig, TopicMap};
#[cfg(feature = "dds")]
pub use serve::SimServer;
