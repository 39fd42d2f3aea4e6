//! Heat stays a rule over the physical state, as the issue asks: food whose base rests within a
//! container's rim, on its floor, while that container rests on a lit stove, warms one level
//! after the scene's `warm_after` (then `hot_after`) seconds; food not so placed cools one level
//! after `cool_after`. The levels and clocks are the kinematic simulator's (`sim`'s rule heat);
//! what differs is that "resting" is read from where the bodies physically are.

use nalgebra::Vector3;
use sim::{
    object::Temperature,
    scene::Heat,
    shape::{CONTAINER_FLOOR, Shape},
};

/// How far above its support an object's base may be and still rest on it (contact
/// penetration and a tilt of a few degrees), metres.
pub const REST_TOLERANCE: f64 = 0.01;

/// Whether an object whose base centre is at `base` rests on (for a container: in) the object
/// of `shape` whose base centre is at `support`: its base within the footprint (a container's
/// rim less its wall) and at the supporting surface's height, within [`REST_TOLERANCE`].
pub fn resting_in(base: Vector3<f64>, support: Vector3<f64>, shape: &Shape) -> bool {
    let (reach, surface) = match *shape {
        Shape::Container { radius, wall, .. } => (radius - wall, CONTAINER_FLOOR),
        Shape::Cylinder { radius, height } => (radius, height),
        Shape::Box { size } => (size[0].min(size[1]) / 2.0, size[2]),
        Shape::Button { .. } => return false,
    };
    let dz = base.z - (support.z + surface);
    (base.xy() - support.xy()).norm() <= reach && (-REST_TOLERANCE..=REST_TOLERANCE).contains(&dz)
}

/// One food's temperature and its clock.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Heating {
    /// The level now.
    pub temperature: Temperature,
    /// Seconds spent heated (or unheated) at this level.
    clock: f64,
    /// Whether it was heated during the last step (a change restarts the clock).
    heated: bool,
}

impl Heating {
    /// A food at `temperature`, its clock at zero.
    pub fn new(temperature: Temperature) -> Self {
        Self { temperature, clock: 0.0, heated: false }
    }

    /// Lets `dt` seconds pass, heated or not; the new level when it changed.
    pub fn advance(&mut self, dt: f64, heated: bool, heat: &Heat) -> Option<Temperature> {
        if self.heated != heated {
            self.heated = heated;
            self.clock = 0.0;
        }
        let (next, after) = match (heated, self.temperature) {
            (true, Temperature::Cold) => (Temperature::Warm, heat.warm_after),
            (true, Temperature::Warm) => (Temperature::Hot, heat.hot_after),
            (false, Temperature::Hot) => (Temperature::Warm, heat.cool_after),
            (false, Temperature::Warm) => (Temperature::Cold, heat.cool_after),
            _ => {
                self.clock = 0.0;
                return None;
            }
        };
        self.clock += dt;
        // Half a step of slack, so that `after` is reached on the step it is due.
        (self.clock >= after - dt / 2.0).then(|| {
            self.temperature = next;
            self.clock = 0.0;
            next
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn food_rests_in_a_container_within_its_rim_on_its_floor() {
        let dish = Shape::Container { radius: 0.085, height: 0.025, wall: 0.008 };
        let at = Vector3::new(0.65, 0.3, 0.01);
        let floor = at.z + CONTAINER_FLOOR;
        assert!(resting_in(Vector3::new(0.66, 0.31, floor + 0.002), at, &dish));
        // Over the rim, or lifted off the floor by a gripper.
        assert!(!resting_in(Vector3::new(0.65 + 0.08, 0.3, floor), at, &dish));
        assert!(!resting_in(Vector3::new(0.65, 0.3, floor + 0.03), at, &dish));
    }

    #[test]
    fn heated_food_warms_then_gets_hot_and_cools_when_taken_off() {
        let heat = Heat { warm_after: 1.0, hot_after: 1.0, cool_after: 2.0 };
        let mut food = Heating::new(Temperature::Cold);
        let changes: Vec<_> = (0..100).filter_map(|_| food.advance(0.02, true, &heat)).collect();
        assert_eq!(changes, [Temperature::Warm, Temperature::Hot]);
        assert_eq!((0..99).filter_map(|_| food.advance(0.02, false, &heat)).count(), 0);
        assert_eq!(food.advance(0.02, false, &heat), Some(Temperature::Warm));
    }
}
