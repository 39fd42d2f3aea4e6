//! What a demonstration must have achieved in the world for it to be kept.

use nalgebra::{Vector2, Vector3};

use crate::object::ObjectId;
use crate::world::World;

/// What a demonstration must have achieved.
#[derive(Debug, Clone, Copy)]
pub(super) enum ExpectedEffect {
    Toggled(Option<ObjectId>, Option<bool>),
    Holding(ObjectId),
    RestsIn(ObjectId, ObjectId),
    Moved(ObjectId, Vector3<f64>, Vector2<f64>),
    AtSide(ObjectId, Vector3<f64>, Vector3<f64>),
}

impl ExpectedEffect {
    /// Whether `world` shows the effect; if not, what it shows instead.
    pub(super) fn verify(&self, world: &World) -> Result<(), String> {
        match *self {
            ExpectedEffect::Toggled(Some(stove), Some(before)) => {
                let after = world.object(stove).is_lit();
                if after == before {
                    return Err(format!("{} did not switch", world.object(stove).name()));
                }
            }
            ExpectedEffect::Toggled(..) => {}
            ExpectedEffect::Holding(food) => {
                if world.end_effector().attached() != Some(food) {
                    return Err(format!("{} is not held", world.object(food).name()));
                }
            }
            ExpectedEffect::RestsIn(food, into) => {
                if !world.rests_on(food, into) {
                    return Err(format!(
                        "{} does not rest in {}",
                        world.object(food).name(),
                        world.object(into).name()
                    ));
                }
            }
            ExpectedEffect::Moved(block, before, by) => {
                let moved = world.object(block).position().xy() - before.xy();
                if (moved - by).norm() > 0.01 {
                    return Err(format!(
                        "{} moved by ({:.3}, {:.3}) instead of ({:.3}, {:.3})",
                        world.object(block).name(),
                        moved.x,
                        moved.y,
                        by.x,
                        by.y
                    ));
                }
            }
            ExpectedEffect::AtSide(block, before, side) => {
                let moved = (world.object(block).position() - before).norm();
                let off = (world.end_effector().position() - side).norm();
                if moved > 0.005 || off > 0.01 {
                    return Err(format!(
                        "the block moved {moved:.3} m, the end-effector is {off:.3} m off its side"
                    ));
                }
            }
        }
        Ok(())
    }
}
