//! The standard ROS 2 message types the robot interface uses, one module per ROS package, each
//! type with the fields of its `.msg` file in their order (CDR has no field names: the order is
//! the format).

pub mod builtin_interfaces;
pub mod control_msgs;
pub mod geometry_msgs;
pub mod sensor_msgs;
pub mod std_msgs;
pub mod tf2_msgs;

/// Implements [`crate::cdr::Message`] for `$type` of ROS package `$package`, with its ROS 2 and
/// DDS names.
macro_rules! message {
    ($package:literal, $type:ident) => {
        impl $crate::cdr::Message for $type {
            const ROS_TYPE: &'static str = concat!($package, "/msg/", stringify!($type));
            const DDS_TYPE: &'static str =
                concat!($package, "::msg::dds_::", stringify!($type), "_");
        }
    };
}
pub(crate) use message;
