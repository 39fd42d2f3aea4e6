//! [`MujocoRobot`]: a scene's [`Model`] stepped by MuJoCo, driven through the executor's
//! [`Robot`] trait.
//!
//! - The hand follows the end-effector velocity command as MoveIt Servo drives an arm: each axis
//!   is a velocity servo with a force limit ([`crate::gripper::ARM_FORCE`]), not a mocap target.
//!   A velocity servo stores no position error, so a hand stopped by a wall or a rim pushes with
//!   at most that force and does not lunge when freed, and the twist is what the trait commands.
//! - The fingers are position servos with a force limit, their target moved towards the
//!   commanded openness at the scene's `gripper_rate`. Nothing attaches: food stays in the hand
//!   by friction, or slips.
//! - "Held" comes from the gripper's own signals: the fingers commanded closed further than they
//!   are (stalled on something), both pads touching the same body. Openness is measured from the
//!   finger joints, so a hand closed on the 5 cm croissant reads about 45.
//! - A button toggles its stoves when its cap goes down past half its travel, and can toggle
//!   again once its spring has brought it back above a quarter of it. Heat is the rule of
//!   [`crate::heat`] over where the bodies are.
//! - Perturbations: moves are teleports of free bodies (with what rests in them, upright, at
//!   rest), a shove of the arm is an offset of the hand (with what it holds), a hold stops the
//!   arm's command for its duration; switches and noise changes act as in the simulator.

use std::sync::Arc;

use executor::{
    Robot,
    report::PerturbationReport,
    robot::{ArmState, RobotError, object_view},
    snapshot::{AttrValue, Snapshot},
};
use mujoco_rs::prelude::*;
use nalgebra::Vector3;
use sim::{
    Scene,
    noise::Noise,
    object::{Kind, ObjectId, Temperature},
    perturbation::{Perturbation, Placement, Schedule},
    scene::Heat,
    shape::Shape,
};

use crate::heat::{Heating, resting_in};
use crate::model::{ARM_JOINTS, FINGER_JOINTS, HAND_BODY, Model, Motion, PAD_GEOMS, PHYSICS_STEP};
use crate::schedule::Armed;

/// MuJoCo refused a generated model (a bug here, or a scene MuJoCo cannot represent).
#[derive(Debug, thiserror::Error)]
#[error("MuJoCo rejected the model of scene `{scene}`: {reason}")]
pub struct MujocoError {
    /// The scene's name.
    pub scene: String,
    /// MuJoCo's message.
    pub reason: String,
}

/// One scene object in the model.
#[derive(Debug, Clone)]
struct Body {
    name: String,
    kind: Kind,
    shape: Shape,
    motion: Motion,
    /// Its body id (the world body, 0, for static objects).
    body: usize,
    /// Where its joint's position starts in `qpos`, and its velocity in `qvel` (free bodies and
    /// buttons).
    qpos: usize,
    qvel: usize,
    /// Its static geom's position (the base centre) for a static object.
    fixed: Vector3<f64>,
    lit: bool,
    pressed: bool,
    heating: Option<Heating>,
    controls: Vec<usize>,
}

/// The addresses of the hand's joints and actuators.
#[derive(Debug, Clone, Copy)]
struct Hand {
    body: usize,
    arm_qpos: [usize; 3],
    finger_qpos: [usize; 2],
    arm_actuators: [usize; 3],
    finger_actuators: [usize; 2],
    pads: [usize; 2],
}

/// A scene in MuJoCo, as a robot.
#[derive(Debug)]
pub struct MujocoRobot {
    data: MjData<Arc<MjModel>>,
    bodies: Vec<Body>,
    hand: Hand,
    /// The twist the next period is driven with, m/s.
    velocity: Vector3<f64>,
    /// The commanded openness, and the finger servos' target moving towards it.
    openness_command: f64,
    openness_target: f64,
    gripper_rate: f64,
    /// The hand's geometry (the scene's `robot.fingers`).
    fingers: sim::scene::Fingers,
    period: f64,
    substeps: usize,
    steps: u64,
    held_until: f64,
    /// The body both pads hold, as of the last period.
    held: Option<usize>,
    noise: Noise,
    heat: Heat,
    schedule: Armed,
    table_top: f64,
    /// The scene's objects as they started, for the perturbations' descriptions.
    objects: Vec<sim::object::Object>,
}

impl MujocoRobot {
    /// The scene's world in MuJoCo in its initial state; `seed` drives the sensor noise (the
    /// same stream as the kinematic simulator's), `schedule` the perturbations.
    pub fn new(scene: &Scene, seed: u64, schedule: Option<Schedule>) -> Result<Self, MujocoError> {
        let model = Model::of(scene);
        let rejected = |reason: String| MujocoError { scene: scene.name().to_owned(), reason };
        let mj =
            Arc::new(MjModel::from_xml_string(model.xml()).map_err(|e| rejected(e.to_string()))?);
        let id = |kind: MjtObjBase, name: &str| {
            mj.name_to_id(kind, name).ok_or_else(|| rejected(format!("no {kind:?} named `{name}`")))
        };
        let joint = |name: &str| -> Result<(usize, usize), MujocoError> {
            let j = id(MjtObjBase::mjOBJ_JOINT, name)?;
            Ok((mj.jnt_qposadr()[j] as usize, mj.jnt_dofadr()[j] as usize))
        };
        let mut bodies = Vec::with_capacity(scene.objects().len());
        for (o, motion) in scene.objects().iter().zip(model.motions()) {
            let (body, (qpos, qvel)) = match motion {
                Motion::Static => (0, (0, 0)),
                Motion::Free | Motion::Button { .. } => {
                    (id(MjtObjBase::mjOBJ_BODY, o.name())?, joint(o.name())?)
                }
            };
            bodies.push(Body {
                name: o.name().to_owned(),
                kind: o.kind(),
                shape: *o.shape(),
                motion: *motion,
                body,
                qpos,
                qvel,
                fixed: o.position(),
                lit: o.is_lit(),
                pressed: false,
                heating: o.temperature().map(Heating::new),
                controls: o.controls().iter().map(|c| c.index()).collect(),
            });
        }
        let arm = [joint(ARM_JOINTS[0])?, joint(ARM_JOINTS[1])?, joint(ARM_JOINTS[2])?];
        let actuator = |name: &str| id(MjtObjBase::mjOBJ_ACTUATOR, name);
        let hand = Hand {
            body: id(MjtObjBase::mjOBJ_BODY, HAND_BODY)?,
            arm_qpos: arm.map(|a| a.0),
            finger_qpos: [joint(FINGER_JOINTS[0])?.0, joint(FINGER_JOINTS[1])?.0],
            arm_actuators: [
                actuator(ARM_JOINTS[0])?,
                actuator(ARM_JOINTS[1])?,
                actuator(ARM_JOINTS[2])?,
            ],
            finger_actuators: [actuator(FINGER_JOINTS[0])?, actuator(FINGER_JOINTS[1])?],
            pads: [
                id(MjtObjBase::mjOBJ_GEOM, PAD_GEOMS[0])?,
                id(MjtObjBase::mjOBJ_GEOM, PAD_GEOMS[1])?,
            ],
        };
        let period = scene.time_step();
        let openness = scene.robot().openness;
        let mut data = MjData::new(mj);
        for a in hand.finger_actuators {
            data.ctrl_mut()[a] = scene.robot().fingers.gap_of_openness(openness) / 2.0;
        }
        data.forward();
        Ok(Self {
            data,
            bodies,
            hand,
            velocity: Vector3::zeros(),
            openness_command: openness,
            openness_target: openness,
            gripper_rate: scene.robot().gripper_rate,
            fingers: scene.robot().fingers,
            period,
            substeps: ((period / PHYSICS_STEP).round() as usize).max(1),
            steps: 0,
            held_until: 0.0,
            held: None,
            noise: Noise::new(scene.sensing().position_noise, seed),
            heat: *scene.heat(),
            schedule: Armed::new(schedule),
            table_top: scene.table().top,
            objects: scene.objects().to_vec(),
        })
    }

    /// The true position of the centre of scene object `index`'s base.
    pub fn position(&self, index: usize) -> Vector3<f64> {
        base_of(&self.bodies[index], &self.data)
    }

    /// The mass MuJoCo gives scene object `index`'s body, kilograms (`None` for a static one).
    pub fn body_mass(&self, index: usize) -> Option<f64> {
        let b = &self.bodies[index];
        (b.motion != Motion::Static).then(|| self.data.model().body_mass()[b.body])
    }

    /// The hand's true position (the pinch point).
    pub fn hand_position(&self) -> Vector3<f64> {
        Vector3::from(self.data.xpos()[self.hand.body])
    }

    /// The gap between the pads, metres.
    fn gap(&self) -> f64 {
        let q = self.data.qpos();
        q[self.hand.finger_qpos[0]] + q[self.hand.finger_qpos[1]]
    }

    /// What the gripper holds: the scene object both pads touch while the fingers are commanded
    /// closed further than they are (stalled on it, as a real gripper's joint reads). Once held,
    /// an object stays held while the fingers stay stalled and no pad touches anything else:
    /// pads that skid on it for a step (the food touching down, the hand pressing on) have not
    /// let it go.
    fn gripped(&self) -> Option<usize> {
        let target = self.fingers.gap_of_openness(self.openness_target);
        if target > self.gap() - 0.002 {
            return None;
        }
        let geom_body = self.data.model().geom_bodyid();
        let mut touched: [Option<usize>; 2] = [None, None];
        for c in self.data.contact() {
            let (g1, g2) = (c.geom[0] as usize, c.geom[1] as usize);
            for (pad, slot) in self.hand.pads.iter().zip(touched.iter_mut()) {
                let other = if g1 == *pad {
                    g2
                } else if g2 == *pad {
                    g1
                } else {
                    continue;
                };
                *slot = Some(geom_body[other] as usize);
            }
        }
        let object = |body: usize| self.bodies.iter().position(|o| o.body == body);
        match touched {
            [Some(a), Some(b)] if a == b && a != 0 => object(a),
            _ => self
                .held
                .filter(|&h| touched.iter().flatten().all(|&body| body == self.bodies[h].body)),
        }
    }

    /// Sets a free body's base centre to `to`, upright and at rest.
    fn place(&mut self, index: usize, to: Vector3<f64>) {
        let (qpos, qvel) = (self.bodies[index].qpos, self.bodies[index].qvel);
        let q = self.data.qpos_mut();
        q[qpos..qpos + 7].copy_from_slice(&[to.x, to.y, to.z, 1.0, 0.0, 0.0, 0.0]);
        self.data.qvel_mut()[qvel..qvel + 6].fill(0.0);
    }

    /// Where an object moved to `xy` comes to rest: on the highest support there other than
    /// itself and what it carries, else the table.
    fn rest_height(&self, moved: &[usize], xy: nalgebra::Vector2<f64>) -> f64 {
        let mut z = self.table_top;
        for (j, b) in self.bodies.iter().enumerate() {
            if moved.contains(&j) || !matches!(b.kind, Kind::Stove | Kind::Container | Kind::Block)
            {
                continue;
            }
            let p = self.position(j);
            if b.shape.supports_at(xy - p.xy()) {
                z = z.max(p.z + b.shape.support_height());
            }
        }
        z
    }

    fn apply(&mut self, perturbation: &Perturbation) {
        match *perturbation {
            Perturbation::MoveObject { object, to } => {
                let i = object.index();
                if self.bodies[i].motion != Motion::Free {
                    return;
                }
                let from = self.position(i);
                // What rests in it moves along.
                let mut moved = vec![i];
                for (j, b) in self.bodies.iter().enumerate() {
                    if j != i
                        && b.motion == Motion::Free
                        && resting_in(self.position(j), from, &self.bodies[i].shape)
                    {
                        moved.push(j);
                    }
                }
                let xy = match to {
                    Placement::At(xy) => xy,
                    Placement::Onto(target) => self.position(target.index()).xy(),
                    Placement::Shift(by) => from.xy() + by,
                };
                let z = self.rest_height(&moved, xy);
                let delta = Vector3::new(xy.x, xy.y, z) - from;
                for j in moved {
                    let p = self.position(j) + delta;
                    self.place(j, p);
                }
            }
            Perturbation::DisplaceEndEffector { by } => {
                let held = self.held;
                let q = self.data.qpos_mut();
                for (k, adr) in self.hand.arm_qpos.iter().enumerate() {
                    q[*adr] += by[k];
                }
                if let Some(h) = held {
                    // Its frame moves with the hand, however it hangs in the grip.
                    let qpos = self.bodies[h].qpos;
                    let q = self.data.qpos_mut();
                    for k in 0..3 {
                        q[qpos + k] += by[k];
                    }
                }
            }
            Perturbation::HoldEndEffector { seconds } => self.held_until = self.time() + seconds,
            Perturbation::SwitchStove { stove, lit } => self.bodies[stove.index()].lit = lit,
            Perturbation::SetNoise { sigma } => self.noise.set_sigma(sigma),
        }
        self.data.forward();
    }

    /// Buttons pressed past half their travel toggle their stoves; heat follows the bodies.
    fn update_rules(&mut self) {
        let q = self.data.qpos();
        let mut toggles = Vec::new();
        for b in &mut self.bodies {
            let Motion::Button { travel } = b.motion else { continue };
            let sunk = -q[b.qpos];
            if !b.pressed && sunk >= travel / 2.0 {
                b.pressed = true;
                toggles.extend(b.controls.iter().copied());
            } else if b.pressed && sunk <= travel / 4.0 {
                b.pressed = false;
            }
        }
        for s in toggles {
            self.bodies[s].lit = !self.bodies[s].lit;
        }
        let (dt, heat) = (self.period, self.heat);
        for i in 0..self.bodies.len() {
            if self.bodies[i].heating.is_none() {
                continue;
            }
            let heated = self.held != Some(i) && self.heated(i);
            if let Some(h) = &mut self.bodies[i].heating {
                h.advance(dt, heated, &heat);
            }
        }
    }

    /// Whether food `i` rests in a container that rests on a lit stove.
    fn heated(&self, i: usize) -> bool {
        let food = self.position(i);
        self.bodies.iter().enumerate().any(|(c, container)| {
            container.kind == Kind::Container
                && resting_in(food, self.position(c), &container.shape)
                && self.bodies.iter().enumerate().any(|(s, stove)| {
                    stove.kind == Kind::Stove
                        && stove.lit
                        && resting_in(self.position(c), self.position(s), &stove.shape)
                })
        })
    }

    /// A food's temperature, a stove's state: what the world is, for tests.
    pub fn temperature(&self, index: usize) -> Option<Temperature> {
        self.bodies[index].heating.map(|h| h.temperature)
    }

    /// Whether stove `index` is lit.
    pub fn is_lit(&self, index: usize) -> bool {
        self.bodies[index].lit
    }

    /// How scene object `index` moves in the model.
    pub fn motion(&self, index: usize) -> Motion {
        self.bodies[index].motion
    }

    /// The scene object the gripper holds, as of the last period.
    pub fn holding(&self) -> Option<usize> {
        self.held
    }

    /// Puts the physics world in the kinematic world's state, as a person sets up a kinesthetic
    /// demonstration: every free body where `world` has it (upright, at rest), stoves lit and
    /// food temperatures as there, the hand at its end-effector with its openness, and a food
    /// the kinematic gripper holds placed between the pads with the fingers closed on it
    /// (commanded shut, stopped at its width). The time stays where it is.
    pub fn arrange_like(&mut self, world: &sim::World) {
        for (i, o) in world.objects().iter().enumerate() {
            let b = &mut self.bodies[i];
            b.lit = o.is_lit();
            if let (Some(h), Some(t)) = (&mut b.heating, o.temperature()) {
                *h = Heating::new(t);
            }
            if b.motion == Motion::Free {
                self.place(i, o.position());
            }
        }
        let ee = world.end_effector();
        let offset = ee.position() - self.hand_position();
        let held = ee.attached().map(|id| id.index());
        // The pads close along y: on a food's width, on a container's handle.
        let gap = match held.map(|i| self.bodies[i].shape) {
            Some(Shape::Box { size }) => size[1],
            Some(Shape::Cylinder { radius, .. }) => 2.0 * radius,
            Some(Shape::Container { .. }) => 2.0 * crate::model::HANDLE_HALF_WIDTH,
            _ => self.fingers.gap_of_openness(ee.openness()),
        };
        let q = self.data.qpos_mut();
        for (k, adr) in self.hand.arm_qpos.iter().enumerate() {
            q[*adr] += offset[k];
        }
        for adr in self.hand.finger_qpos {
            q[adr] = gap / 2.0;
        }
        self.data.qvel_mut().fill(0.0);
        let openness = if held.is_some() { 0.0 } else { ee.openness() };
        (self.openness_command, self.openness_target) = (openness, openness);
        for a in self.hand.finger_actuators {
            self.data.ctrl_mut()[a] = self.fingers.gap_of_openness(openness) / 2.0;
        }
        self.velocity = Vector3::zeros();
        self.data.forward();
        self.held = held;
    }
}

impl Robot for MujocoRobot {
    fn time(&self) -> f64 {
        self.steps as f64 * self.period
    }

    fn period(&self) -> f64 {
        self.period
    }

    fn observe(&mut self, snapshot: &mut Snapshot) -> Result<(), RobotError> {
        let hand = self.hand_position();
        snapshot.time = self.time();
        snapshot.end_effector = self.noise.perturb(hand);
        snapshot.openness = self.fingers.openness_of_gap(self.gap());
        snapshot.held_known = true;
        let held = self.held.map(|i| &self.bodies[i].name);
        if snapshot.held.as_ref() != held {
            snapshot.held = held.cloned();
        }
        for i in 0..self.bodies.len() {
            let position = self.noise.perturb(self.position(i));
            let b = &self.bodies[i];
            let view = snapshot
                .objects
                .entry(b.name.clone())
                .or_insert_with(|| object_view(&b.shape, position));
            view.position = position;
            let attributes = [
                b.heating
                    .map(|h| ("temperature", AttrValue::Text(h.temperature.as_str().to_owned()))),
                (b.kind == Kind::Stove).then_some(("lit", AttrValue::Bool(b.lit))),
                (b.kind == Kind::Button).then_some(("pressed", AttrValue::Bool(b.pressed))),
            ];
            for (key, value) in attributes.into_iter().flatten() {
                if view.attributes.get(key) != Some(&value) {
                    view.attributes.insert(key.to_owned(), value);
                }
            }
        }
        if !hand.iter().all(|v| v.is_finite()) {
            return Err(RobotError::Invalid {
                source_name: "MuJoCo".to_owned(),
                why: format!("the simulation diverged at {} s", self.time()),
            });
        }
        Ok(())
    }

    fn arm(&self) -> ArmState {
        ArmState {
            position: self.hand_position(),
            openness: self.fingers.openness_of_gap(self.gap()),
            held: self.time() < self.held_until,
        }
    }

    fn move_end_effector(&mut self, displacement: Vector3<f64>) -> Result<(), RobotError> {
        self.velocity = displacement / self.period;
        Ok(())
    }

    fn drive_gripper(&mut self, openness: f64) -> Result<(), RobotError> {
        self.openness_command = openness.clamp(0.0, 100.0);
        Ok(())
    }

    fn advance(&mut self, perturbed: &mut Vec<PerturbationReport>) -> Result<(), RobotError> {
        let slack = self.period / 2.0;
        loop {
            let (hand, now) = (self.hand_position(), self.time());
            let (bodies, data) = (&self.bodies, &self.data);
            let centre = |id: ObjectId| {
                let b = &bodies[id.index()];
                base_of(b, data) + Vector3::new(0.0, 0.0, b.shape.height() / 2.0)
            };
            let Some(p) = self.schedule.due(now, slack, hand, centre) else { break };
            let target = match p {
                Perturbation::MoveObject { object, .. } => Some(object.index()),
                _ => None,
            };
            let before_hand = self.hand_position();
            let before = target.map(|i| self.position(i));
            self.apply(&p);
            let (name, from, to) = match (p, target) {
                (Perturbation::MoveObject { .. }, Some(i)) => (
                    Some(self.bodies[i].name.clone()),
                    before.map(Into::into),
                    Some(self.position(i).into()),
                ),
                (Perturbation::DisplaceEndEffector { .. }, _) => (
                    Some("end-effector".to_owned()),
                    Some(before_hand.into()),
                    Some(self.hand_position().into()),
                ),
                (Perturbation::HoldEndEffector { .. }, _) => {
                    (Some("end-effector".to_owned()), None, None)
                }
                (Perturbation::SwitchStove { stove, .. }, _) => {
                    (Some(self.bodies[stove.index()].name.clone()), None, None)
                }
                _ => (None, None, None),
            };
            perturbed.push(PerturbationReport {
                time: self.time(),
                description: p.describe(&self.objects),
                target: name,
                from,
                to,
            });
        }
        let holding = self.time() < self.held_until;
        let velocity = if holding { Vector3::zeros() } else { self.velocity };
        if !holding {
            let step = self.gripper_rate * self.period;
            let d = (self.openness_command - self.openness_target).clamp(-step, step);
            self.openness_target += d;
        }
        let half_gap = self.fingers.gap_of_openness(self.openness_target) / 2.0;
        {
            let ctrl = self.data.ctrl_mut();
            for (k, a) in self.hand.arm_actuators.iter().enumerate() {
                ctrl[*a] = velocity[k];
            }
            for a in self.hand.finger_actuators {
                ctrl[a] = half_gap;
            }
        }
        for _ in 0..self.substeps {
            self.data.step();
        }
        self.steps += 1;
        self.held = self.gripped();
        self.update_rules();
        Ok(())
    }

    fn set_phase(&mut self, label: Option<&str>) {
        let now = self.time();
        self.schedule.set_phase(label, now);
    }
}

/// The true position of the centre of an object's base, where it rests: a static object's
/// place; a button's frame; for a free body, the point under its centre at its lowest extent,
/// wherever it has rotated (a croissant tipped onto its side in the pan rests on the floor, its
/// base frame 2.5 cm up; the kinematic simulator's positions, which never rotate, are the same
/// point).
fn base_of(b: &Body, data: &MjData<Arc<MjModel>>) -> Vector3<f64> {
    match b.motion {
        Motion::Static => b.fixed,
        Motion::Button { .. } => Vector3::from(data.xpos()[b.body]),
        Motion::Free => {
            let m = data.xmat()[b.body];
            let frame = Vector3::from(data.xpos()[b.body]);
            // The body's z axis in the world (the third column), and the shape's half height.
            let axis = Vector3::new(m[2], m[5], m[8]);
            let centre = frame + axis * (b.shape.height() / 2.0);
            centre - Vector3::new(0.0, 0.0, half_extent_z(&b.shape, &m))
        }
    }
}

/// How far a shape rotated by `m` (row-major) reaches below its centre.
fn half_extent_z(shape: &Shape, m: &[f64; 9]) -> f64 {
    // The world's z in the body's frame: the third row.
    let up = [m[6].abs(), m[7].abs(), m[8].abs()];
    match *shape {
        Shape::Box { size } => (up[0] * size[0] + up[1] * size[1] + up[2] * size[2]) / 2.0,
        Shape::Cylinder { radius, height }
        | Shape::Container { radius, height, .. }
        | Shape::Button { radius, height, .. } => {
            up[2] * height / 2.0 + radius * (1.0 - up[2] * up[2]).max(0.0).sqrt()
        }
    }
}
