//! The recording of a demonstration: one [`Sample`] per world step, from the world's
//! observation.

use std::collections::BTreeMap;

use nalgebra::Vector3;
use skills::demonstration::Sample;

use super::{HELD, TARGET};
use crate::object::{Kind, ObjectId, Temperature};
use crate::observation::Observation;
use crate::reference_point::ReferencePoint;
use crate::world::World;

/// Collects samples from the world's observations.
#[derive(Debug)]
pub(super) struct Recorder {
    start: f64,
    reference: ObjectId,
    /// From the reference's position to the point recorded as `target`.
    target_offset: Vector3<f64>,
    held: Option<ObjectId>,
    pub(super) samples: Vec<Sample>,
    /// The teacher's motion, one step per sample after the first.
    pub(super) motion: Vec<super::TeacherStep>,
    observation: Observation,
    food: Option<ObjectId>,
    stove: Option<ObjectId>,
}

impl Recorder {
    /// A recorder of `reference` at `point` (checked by the script: a handle is a container's)
    /// and of `held`, the object in the hand.
    pub(super) fn new(
        world: &World,
        reference: ObjectId,
        point: ReferencePoint,
        held: Option<ObjectId>,
    ) -> Self {
        let target_offset = point.offset(world.object(reference).shape()).unwrap_or_default();
        let food = world.objects().iter().position(|o| o.kind() == Kind::Food);
        let stove = world
            .objects()
            .iter()
            .find(|o| o.kind() == Kind::Button && !o.controls().is_empty())
            .map(|b| b.controls()[0]);
        Self {
            start: world.time(),
            reference,
            target_offset,
            held,
            samples: Vec::new(),
            motion: Vec::new(),
            observation: Observation::default(),
            food: food.map(|i| ObjectId(i as u16)),
            stove,
        }
    }

    /// Records the world as observed now.
    pub(super) fn sample(&mut self, world: &mut World) {
        world.observe_into(&mut self.observation);
        let obs = &self.observation;
        let mut objects = BTreeMap::new();
        for o in &obs.objects {
            if o.kind != Kind::Wall {
                objects.insert(o.name.to_string(), round_position(o.position));
            }
        }
        let target =
            round_position(obs.objects[self.reference.index()].position + self.target_offset);
        objects.insert(TARGET.to_owned(), target);
        if let Some(held) = self.held {
            objects.insert(HELD.to_owned(), round_position(obs.objects[held.index()].position));
        }
        let mut states = BTreeMap::new();
        if let Some(food) = self.food {
            // Anything in the gripper: the food, or a container taken by its handle.
            let grasped = obs.attached.is_some();
            states.insert("grasped".to_owned(), grasped.to_string());
            let t = obs.objects[food.index()].attributes.temperature.unwrap_or(Temperature::Cold);
            states.insert("temperature".to_owned(), t.as_str().to_owned());
        }
        if let Some(stove) = self.stove {
            let lit = obs.objects[stove.index()].attributes.lit.unwrap_or(false);
            states.insert("stove".to_owned(), if lit { "on" } else { "off" }.to_owned());
        }
        self.samples.push(Sample {
            t: round_time(obs.time - self.start),
            end_effector: round_position(obs.end_effector),
            openness: (obs.openness * 1e3).round() / 1e3,
            objects,
            states,
        });
    }
}

/// Positions rounded to 10 µm, far below the motion capture's noise: the digits beyond carry
/// nothing and would triple the files' size.
pub fn round_position(p: Vector3<f64>) -> Vector3<f64> {
    p.map(|v| (v * 1e5).round() / 1e5)
}

/// Times rounded to the microsecond so that steps × dt prints identically everywhere.
pub fn round_time(t: f64) -> f64 {
    (t * 1e6).round() / 1e6
}
