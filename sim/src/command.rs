//! What the controller asks of the arm at one step.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// One step's command: move the end-effector by `displacement` (robot base frame, metres; the
/// world clips it to the speed limit × time step and to the arm's reach) and drive the gripper
/// towards `openness` (0 closed .. 100 open, clamped; the gripper moves at its rate).
/// Non-finite values are ignored (no movement, openness unchanged).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Command {
    /// The end-effector displacement wanted this step, metres (clipped by the reach rule).
    pub displacement: Vector3<f64>,
    /// The gripper openness to drive to, 0 closed … 100 open.
    pub openness: f64,
}

impl Command {
    /// A command to move by `displacement` with the gripper driven to `openness`.
    pub fn new(displacement: Vector3<f64>, openness: f64) -> Self {
        Self { displacement, openness }
    }

    /// Stay where you are with the gripper at `openness`.
    pub fn hold(openness: f64) -> Self {
        Self { displacement: Vector3::zeros(), openness }
    }
}
