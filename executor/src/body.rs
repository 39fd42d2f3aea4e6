//! The bodies that move with the end-effector and can push a container: the end-effector's
//! sphere and what the gripper holds. The rim guard (`guard.rs`) and the repellers
//! (`repeller.rs`) both look at them.

use nalgebra::Vector3;

use crate::snapshot::Snapshot;

/// A body that could push a container: its axis on the table plane, its radius and its height
/// interval.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Body {
    pub xy: [f64; 2],
    pub radius: f64,
    pub bottom: f64,
    pub top: f64,
}

impl Body {
    /// The body after `d`.
    pub fn moved(&self, d: &Vector3<f64>) -> Self {
        Self {
            xy: [self.xy[0] + d.x, self.xy[1] + d.y],
            radius: self.radius,
            bottom: self.bottom + d.z,
            top: self.top + d.z,
        }
    }
}

/// The end-effector's body (a sphere of `radius`, as a cylinder of its height) and the held
/// object's, when the gripper holds one the snapshot shows.
pub(crate) fn moving_bodies(snapshot: &Snapshot, radius: f64) -> [Option<Body>; 2] {
    let p = snapshot.end_effector;
    let hand = Body { xy: [p.x, p.y], radius, bottom: p.z - radius, top: p.z + radius };
    let held = snapshot.held.as_deref().and_then(|h| snapshot.object(h)).map(|o| Body {
        xy: [o.position.x, o.position.y],
        radius: o.radius,
        bottom: o.position.z,
        top: o.position.z + o.height,
    });
    [Some(hand), held]
}
