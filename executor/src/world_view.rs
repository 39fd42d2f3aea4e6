//! The simulator seen through the executor's [`Snapshot`]: shapes are read once from the scene,
//! positions and attributes refreshed every cycle in place (no allocation in steady state).

use std::collections::BTreeMap;

use nalgebra::Vector3;
use sim::{Observation, Shape, World};

use crate::snapshot::{AttrValue, ObjectView, ShapeKind, Snapshot};

/// Keeps a [`Snapshot`] in step with a [`World`].
#[derive(Debug, Clone)]
pub(crate) struct WorldView {
    snapshot: Snapshot,
    observation: Observation,
    /// Object names in scene order (`observation.objects[i]`).
    names: Vec<String>,
}

/// The executor's geometry of a simulator object.
pub(crate) fn object_view(shape: &Shape, position: Vector3<f64>) -> ObjectView {
    let (kind, radius, inner_radius, size) = match *shape {
        Shape::Cylinder { radius, height } => {
            (ShapeKind::Cylinder, radius, radius, [2.0 * radius, 2.0 * radius, height])
        }
        Shape::Box { size } => {
            (ShapeKind::Box, shape.bounding_radius(), size[0].min(size[1]) / 2.0, size)
        }
        Shape::Container { radius, height, wall } => {
            (ShapeKind::Container, radius, radius - wall, [2.0 * radius, 2.0 * radius, height])
        }
        Shape::Button { radius, height, .. } => {
            (ShapeKind::Button, radius, radius, [2.0 * radius, 2.0 * radius, height])
        }
    };
    ObjectView {
        kind,
        position,
        radius,
        inner_radius,
        height: shape.height(),
        size,
        attributes: BTreeMap::new(),
    }
}

impl WorldView {
    pub(crate) fn new(world: &mut World) -> Self {
        let objects: BTreeMap<String, ObjectView> = world
            .objects()
            .iter()
            .map(|o| (o.name().to_string(), object_view(o.shape(), o.position())))
            .collect();
        let names = world.objects().iter().map(|o| o.name().to_string()).collect();
        let mut view = Self {
            snapshot: Snapshot {
                time: 0.0,
                end_effector: Vector3::zeros(),
                openness: 0.0,
                held: None,
                held_known: true,
                objects,
            },
            observation: Observation::default(),
            names,
        };
        view.refresh(world);
        view
    }

    /// Observes the world (drawing fresh sensor noise) and updates the snapshot.
    pub(crate) fn refresh(&mut self, world: &mut World) -> &Snapshot {
        world.observe_into(&mut self.observation);
        let obs = &self.observation;
        let snap = &mut self.snapshot;
        snap.time = obs.time;
        snap.end_effector = obs.end_effector;
        snap.openness = obs.openness;
        let held = obs.attached.and_then(|id| self.names.get(id.index()));
        if snap.held.as_ref() != held {
            snap.held = held.cloned();
        }
        for (o, name) in obs.objects.iter().zip(&self.names) {
            let Some(view) = snap.objects.get_mut(name) else { continue };
            view.position = o.position;
            for (key, value) in o.attributes.iter() {
                let same = match (view.attributes.get(key), value) {
                    (Some(AttrValue::Bool(a)), sim::AttributeValue::Bool(b)) => *a == b,
                    (Some(AttrValue::Text(a)), sim::AttributeValue::Level(t)) => a == t.as_str(),
                    _ => false,
                };
                if !same {
                    let value = match value {
                        sim::AttributeValue::Bool(b) => AttrValue::Bool(b),
                        sim::AttributeValue::Level(t) => AttrValue::Text(t.as_str().to_string()),
                    };
                    view.attributes.insert(key.to_string(), value);
                }
            }
        }
        &self.snapshot
    }

    pub(crate) fn snapshot(&self) -> &Snapshot {
        &self.snapshot
    }
}
