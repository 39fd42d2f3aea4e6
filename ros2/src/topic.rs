//! ROS 2 topic names as DDS sees them.

/// The DDS topic of ROS 2 topic `topic`: ROS 2 prefixes `rt` (ROS topic) to the absolute name,
/// so `/tf` travels as `rt/tf` and `servo_node/delta_twist_cmds` as
/// `rt/servo_node/delta_twist_cmds`.
///
/// ```
/// assert_eq!(planner_ros2::topic::dds_topic_name("/tf"), "rt/tf");
/// assert_eq!(planner_ros2::topic::dds_topic_name("stove4/lit"), "rt/stove4/lit");
/// ```
pub fn dds_topic_name(topic: &str) -> String {
    format!("rt/{}", topic.trim_start_matches('/'))
}
