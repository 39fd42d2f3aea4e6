//! The robot's end-effector: a point between the gripper's fingers, with a gripper.

use nalgebra::Vector3;

use crate::object::ObjectId;

/// Open means openness ≥ this: the skills crate's threshold, the one its networks discretise
/// the gripper with (paper 4.1).
pub use skills::augmentation::OPEN_THRESHOLD;

/// The end-effector's true state.
#[derive(Debug, Clone, PartialEq)]
pub struct EndEffector {
    pub(crate) position: Vector3<f64>,
    pub(crate) openness: f64,
    pub(crate) attached: Option<ObjectId>,
    /// The held object's position relative to the end-effector, fixed at the grasp.
    pub(crate) attached_offset: Vector3<f64>,
    /// Commands are ignored until this time (the temporal perturbation).
    pub(crate) held_until: f64,
}

impl EndEffector {
    /// The true position (the grasp point between the fingers), robot base frame, metres.
    pub fn position(&self) -> Vector3<f64> {
        self.position
    }

    /// Gripper openness, 0 (closed) to 100 (open).
    pub fn openness(&self) -> f64 {
        self.openness
    }

    /// Whether the gripper counts as open (openness ≥ 50).
    pub fn is_open(&self) -> bool {
        self.openness >= OPEN_THRESHOLD
    }

    /// The object held in the gripper.
    pub fn attached(&self) -> Option<ObjectId> {
        self.attached
    }

    /// The time until which a perturbation holds the end-effector still (in the past when free).
    pub fn held_until(&self) -> f64 {
        self.held_until
    }
}
