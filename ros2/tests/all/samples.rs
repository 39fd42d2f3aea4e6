//! One sample value per message type, with the values that catch encoders out: alignment after
//! odd-length strings, empty and non-empty sequences, negative and fractional numbers.

use planner_ros2::msg::builtin_interfaces::Time;
use planner_ros2::msg::control_msgs::GripperCommand;
use planner_ros2::msg::geometry_msgs::{
    Point, Pose, PoseStamped, Quaternion, Transform, TransformStamped, Twist, TwistStamped, Vector3,
};
use planner_ros2::msg::sensor_msgs::JointState;
use planner_ros2::msg::std_msgs::{self, Bool, Float64, Header};
use planner_ros2::msg::tf2_msgs::TFMessage;

pub fn header(frame: &str) -> Header {
    Header { stamp: Time { sec: 1_765_000_123, nanosec: 456_789 }, frame_id: frame.into() }
}

fn quaternion() -> Quaternion {
    Quaternion { x: 0.0, y: 0.0, z: std::f64::consts::FRAC_1_SQRT_2, w: -0.25 }
}

pub fn transform(child: &str) -> TransformStamped {
    TransformStamped {
        header: header("base_link"),
        child_frame_id: child.into(),
        transform: Transform {
            translation: Vector3 { x: 0.55, y: -0.125, z: 1e-300 },
            rotation: quaternion(),
        },
    }
}

pub fn pose() -> PoseStamped {
    PoseStamped {
        header: header("world"),
        pose: Pose { position: Point { x: 0.4, y: 0.1, z: 0.75 }, orientation: quaternion() },
    }
}

pub fn twist() -> TwistStamped {
    TwistStamped {
        header: header("base"),
        twist: Twist {
            linear: Vector3 { x: 0.5, y: -0.0, z: 0.1 },
            angular: Vector3 { x: 0.0, y: 0.0, z: -3.5 },
        },
    }
}

pub fn joint_state() -> JointState {
    JointState {
        header: header(""),
        name: vec!["finger_left".into(), "r".into()],
        position: vec![0.04, 0.039],
        velocity: vec![],
        effort: vec![1.5],
    }
}

pub fn tf() -> TFMessage {
    TFMessage { transforms: vec![transform("croissant"), transform("gripper_tip")] }
}

pub fn time() -> Time {
    Time { sec: -2, nanosec: 999_999_999 }
}

pub fn bool() -> Bool {
    Bool { data: true }
}

pub fn string() -> std_msgs::String {
    std_msgs::String { data: "hot — très".into() }
}

pub fn float64() -> Float64 {
    Float64 { data: -273.15 }
}

pub fn gripper() -> GripperCommand {
    GripperCommand { position: 0.08, max_effort: 40.0 }
}

pub fn point() -> Point {
    Point { x: 1.0, y: 2.0, z: -3.0 }
}

pub fn vector3() -> Vector3 {
    Vector3 { x: 0.1, y: 0.2, z: 0.3 }
}
