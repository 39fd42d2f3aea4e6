//! Holding the end-effector's orientation: the skills move positions only, so the twist's
//! angular part does not steer; it only turns the gripper back to the orientation it had when
//! the run began, should the arm drift (a servo's integration error, a wrist that sags).
//!
//! The correction is proportional: the rotation from the orientation now to the one held, as an
//! angular velocity in the base frame that would close it in [`HOLD_TIME`], clipped to
//! [`MAX_ANGULAR_SPEED`]; below [`DEADBAND`] it is zero, so pose noise does not make the wrist
//! jitter. An end-effector pose whose quaternion is not a unit one (drivers that publish a
//! position only often leave it all zeros) has no orientation to hold: the angular part stays
//! zero.
//!
//! ```
//! use nalgebra::{UnitQuaternion, Vector3};
//! use planner_ros2::orientation_hold::{DEADBAND, angular_velocity};
//!
//! let held = UnitQuaternion::identity();
//! // Drifted 0.1 rad about z: turn back about -z.
//! let now = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.1);
//! let w = angular_velocity(&held, &now);
//! assert!(w.z < 0.0 && w.x == 0.0 && w.y == 0.0);
//! // Within the deadband: no correction.
//! let noise = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), DEADBAND / 2.0);
//! assert_eq!(angular_velocity(&held, &noise), Vector3::zeros());
//! ```

use nalgebra::{Quaternion, UnitQuaternion, Vector3};

/// Seconds the correction would take to close the error at constant speed (a time constant
/// of 25 control periods: gentle against the motion the skills command).
pub const HOLD_TIME: f64 = 0.5;
/// The fastest correction, rad/s.
pub const MAX_ANGULAR_SPEED: f64 = 0.5;
/// Errors below this angle (rad, about 0.6°) are not corrected.
pub const DEADBAND: f64 = 0.01;

/// The angular velocity (rad/s, base frame) that turns `now` towards `held`.
pub fn angular_velocity(held: &UnitQuaternion<f64>, now: &UnitQuaternion<f64>) -> Vector3<f64> {
    // `held = error * now`: the error is the rotation still to make, in the base frame.
    let error = held * now.inverse();
    let axis_angle = error.scaled_axis();
    let angle = axis_angle.norm();
    if !angle.is_finite() || angle < DEADBAND {
        return Vector3::zeros();
    }
    let velocity = axis_angle / HOLD_TIME;
    let speed = velocity.norm();
    if speed > MAX_ANGULAR_SPEED { velocity * (MAX_ANGULAR_SPEED / speed) } else { velocity }
}

/// The orientation of quaternion `(x, y, z, w)`, if it is a unit one to within 0.01 of the
/// squared norm (as tf2 accepts them), normalised; `None` otherwise.
pub fn orientation(x: f64, y: f64, z: f64, w: f64) -> Option<UnitQuaternion<f64>> {
    let q = Quaternion::new(w, x, y, z);
    ((q.norm_squared() - 1.0).abs() <= 0.01).then(|| UnitQuaternion::from_quaternion(q))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn applying_the_correction_turns_the_gripper_back_to_the_held_orientation() {
        let held = UnitQuaternion::from_euler_angles(std::f64::consts::PI, 0.0, 0.3);
        let mut now = UnitQuaternion::from_euler_angles(3.0, 0.2, 0.1);
        let period = 0.02;
        for _ in 0..500 {
            let w = angular_velocity(&held, &now);
            assert!(w.norm() <= MAX_ANGULAR_SPEED + 1e-12);
            // An arm integrating the twist in the base frame.
            now = UnitQuaternion::from_scaled_axis(w * period) * now;
        }
        assert!(held.angle_to(&now) < DEADBAND, "{}", held.angle_to(&now));
    }

    #[test]
    fn a_quaternion_that_is_not_a_unit_one_has_no_orientation() {
        assert_eq!(orientation(0.0, 0.0, 0.0, 0.0), None);
        assert_eq!(orientation(0.0, 0.0, 0.0, 2.0), None);
        assert!(orientation(0.0, 0.0, 0.0, 1.001).is_some());
    }
}
