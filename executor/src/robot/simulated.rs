//! The simulator as a [`Robot`]: a [`sim::World`] seen through the executor's [`Snapshot`]
//! (shapes read once, positions and attributes refreshed in place), its perturbation schedules
//! applied and reported. The adapter lives here so that `sim` knows nothing of the executor.

use std::collections::BTreeMap;

use nalgebra::Vector3;
use sim::{
    World,
    command::Command,
    event::Event,
    observation::Observation,
    perturbation::{Perturbation, Schedule},
    shape::Shape,
};

use super::{ArmLimits, ArmState, Robot, RobotError};
use crate::report::{KnockReport, PerturbationReport};
use crate::snapshot::{AttrValue, ObjectView, ShapeKind, Snapshot};

/// A simulated table-top world driven as a robot.
#[derive(Debug, Clone)]
pub struct SimulatedRobot {
    world: World,
    /// The commands the next [`Robot::advance`] steps the world with.
    command: Command,
    observation: Observation,
    /// Object names in scene order (`observation.objects[i]`).
    names: Vec<String>,
    /// What the arm knocked off its support since [`Robot::take_knocks`] was last called.
    knocks: Vec<KnockReport>,
}

impl SimulatedRobot {
    /// The scene's world in its initial state; `seed` drives the sensor noise, `schedule` the
    /// perturbations.
    pub fn new(scene: &sim::Scene, seed: u64, schedule: Option<Schedule>) -> Self {
        let mut world = World::new(scene, seed);
        if let Some(s) = schedule {
            world.set_schedule(s);
        }
        let names = world.objects().iter().map(|o| o.name().to_string()).collect();
        let command = Command::hold(world.end_effector().openness());
        Self { world, command, observation: Observation::default(), names, knocks: Vec::new() }
    }

    /// The simulated world, for what a robot cannot tell (true positions, events).
    pub fn world(&self) -> &World {
        &self.world
    }

    /// Pushes the end-effector by `by` at once (clipped to the reach and the table, a held
    /// object along), as the perturbation schedules do: an in-world evaluation's start after its
    /// setup steps ([`crate::Executor::evaluate_step`]).
    pub(crate) fn displace_end_effector(&mut self, by: Vector3<f64>) {
        self.world.apply(&Perturbation::DisplaceEndEffector { by });
    }

    /// The end-effector displacement the robot was last told to make.
    pub fn last_displacement(&self) -> Vector3<f64> {
        self.command.displacement
    }
}

/// The limits the loop honours on the scene's arm.
pub(crate) fn limits_of(scene: &sim::Scene) -> ArmLimits {
    let robot = scene.robot();
    let region = scene.start_region();
    ArmLimits {
        speed_limit: robot.speed_limit,
        radius: robot.radius,
        start_min: region.min.into(),
        start_max: region.max.into(),
        shoulder: robot.shoulder.into(),
        reach: robot.reach,
        grasp_tolerance: robot.grasp_tolerance,
    }
}

/// The executor's geometry of a scene object at `position`, as every robot of a scene reports it
/// (a real robot's motion capture gives positions only; the shapes come from `scene.yaml`).
pub fn object_view(shape: &Shape, position: Vector3<f64>) -> ObjectView {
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
        handle: shape.handle(),
    }
}

impl Robot for SimulatedRobot {
    fn time(&self) -> f64 {
        self.world.time()
    }

    fn period(&self) -> f64 {
        self.world.time_step()
    }

    /// Draws fresh sensor noise, as each motion-capture frame has its own.
    fn observe(&mut self, snapshot: &mut Snapshot) -> Result<(), RobotError> {
        self.world.observe_into(&mut self.observation);
        let obs = &self.observation;
        snapshot.time = obs.time;
        snapshot.end_effector = obs.end_effector;
        snapshot.openness = obs.openness;
        snapshot.held_known = true;
        let held = obs.attached.and_then(|id| self.names.get(id.index()));
        if snapshot.held.as_ref() != held {
            snapshot.held = held.cloned();
        }
        for ((o, name), truth) in obs.objects.iter().zip(&self.names).zip(self.world.objects()) {
            let view = match snapshot.objects.get_mut(name) {
                Some(view) => view,
                None => snapshot
                    .objects
                    .entry(name.clone())
                    .or_insert_with(|| object_view(truth.shape(), o.position)),
            };
            view.position = o.position;
            for (key, value) in o.attributes.iter() {
                let same = match (view.attributes.get(key), value) {
                    (Some(AttrValue::Bool(a)), sim::observation::AttributeValue::Bool(b)) => {
                        *a == b
                    }
                    (Some(AttrValue::Text(a)), sim::observation::AttributeValue::Level(t)) => {
                        a == t.as_str()
                    }
                    _ => false,
                };
                if !same {
                    let value = match value {
                        sim::observation::AttributeValue::Bool(b) => AttrValue::Bool(b),
                        sim::observation::AttributeValue::Level(t) => {
                            AttrValue::Text(t.as_str().to_string())
                        }
                    };
                    view.attributes.insert(key.to_string(), value);
                }
            }
        }
        Ok(())
    }

    fn arm(&self) -> ArmState {
        let ee = self.world.end_effector();
        ArmState {
            position: ee.position(),
            openness: ee.openness(),
            held: self.world.time() < ee.held_until(),
        }
    }

    fn move_end_effector(&mut self, displacement: Vector3<f64>) -> Result<(), RobotError> {
        self.command.displacement = displacement;
        Ok(())
    }

    fn drive_gripper(&mut self, openness: f64) -> Result<(), RobotError> {
        self.command.openness = openness;
        Ok(())
    }

    /// Steps the world once and reports the scheduled perturbations that fired, with where
    /// their target was and went.
    fn advance(&mut self, perturbed: &mut Vec<PerturbationReport>) -> Result<(), RobotError> {
        let before_ee = self.world.end_effector().position();
        let before: Vec<Vector3<f64>> = self.world.objects().iter().map(|o| o.position()).collect();
        let mut fired: Vec<Perturbation> = Vec::new();
        let mut displaced: Vec<(
            sim::object::ObjectId,
            sim::object::Support,
            sim::object::Support,
        )> = Vec::new();
        for event in self.world.step(&self.command) {
            match *event {
                Event::Perturbed { perturbation } => fired.push(perturbation),
                Event::Displaced { object, from, to } => displaced.push((object, from, to)),
                _ => {}
            }
        }
        let world = &self.world;
        let support = |s: sim::object::Support| match s {
            sim::object::Support::Table => "table".to_string(),
            sim::object::Support::Gripper => "gripper".to_string(),
            sim::object::Support::Object(id) => world.object(id).name().to_string(),
        };
        for (object, from, to) in displaced {
            let o = world.object(object);
            self.knocks.push(KnockReport {
                time: world.time(),
                object: o.name().to_string(),
                container: o.kind() == sim::object::Kind::Container,
                from: support(from),
                to: support(to),
            });
        }
        for p in &fired {
            let description = p.describe(world.objects());
            let (target, from, to) = match p {
                Perturbation::MoveObject { object, .. } => {
                    let o = world.object(*object);
                    let from = before.get(object.index()).copied().unwrap_or(o.position());
                    (Some(o.name().to_string()), Some(from.into()), Some(o.position().into()))
                }
                Perturbation::DisplaceEndEffector { .. } => (
                    Some("end-effector".to_string()),
                    Some(before_ee.into()),
                    Some(world.end_effector().position().into()),
                ),
                Perturbation::HoldEndEffector { .. } => {
                    (Some("end-effector".to_string()), None, None)
                }
                Perturbation::SwitchStove { stove, .. } => {
                    (Some(world.object(*stove).name().to_string()), None, None)
                }
                _ => (None, None, None),
            };
            perturbed.push(PerturbationReport {
                time: world.time(),
                description,
                target,
                from,
                to,
            });
        }
        Ok(())
    }

    fn set_phase(&mut self, label: Option<&str>) {
        self.world.set_phase(label);
    }

    fn take_knocks(&mut self, out: &mut Vec<KnockReport>) {
        out.append(&mut self.knocks);
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;

    /// Drives the end-effector towards `target` in steps the arm can make.
    fn drive_to(robot: &mut SimulatedRobot, target: Vector3<f64>, steps: usize) {
        for _ in 0..steps {
            let d = target - robot.arm().position;
            let d = if d.norm() > 0.004 { d * (0.004 / d.norm()) } else { d };
            robot.move_end_effector(d).unwrap();
            robot.advance(&mut Vec::new()).unwrap();
        }
    }

    #[test]
    fn an_arm_driven_through_a_pan_reports_it_knocked_off_its_stove() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../domains/kitchen/scene.yaml");
        let scene = sim::Scene::from_yaml_file(path).unwrap();
        let mut robot = SimulatedRobot::new(&scene, 1, None);
        let pan = robot.world().objects().iter().find(|o| o.name() == "pan").unwrap().position();
        // From its left (the button stands in front of it), sideways through it at rim height.
        drive_to(&mut robot, pan + Vector3::new(0.0, 0.22, 0.25), 400);
        let mut knocks = Vec::new();
        robot.take_knocks(&mut knocks);
        assert!(knocks.is_empty(), "nothing touched yet: {knocks:?}");
        drive_to(&mut robot, pan + Vector3::new(0.0, 0.22, 0.03), 400);
        drive_to(&mut robot, pan + Vector3::new(0.0, -0.25, 0.03), 400);
        robot.take_knocks(&mut knocks);
        let after = robot.world().objects().iter().find(|o| o.name() == "pan").unwrap().position();
        let knock = knocks.iter().find(|k| k.object == "pan").unwrap_or_else(|| {
            panic!("the pan knocked: {knocks:?}, pan {pan} -> {after}, ee {}", robot.arm().position)
        });
        assert!(knock.container);
        assert_eq!((knock.from.as_str(), knock.to.as_str()), ("stove4", "table"), "{knocks:?}");
        // Taken once: the next call reports only what happened since.
        let mut again = Vec::new();
        robot.take_knocks(&mut again);
        assert!(again.is_empty());
    }
}
