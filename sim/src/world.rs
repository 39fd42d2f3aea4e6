//! The world: a scene in motion. Each [`World::step`] advances it by one fixed time step under a
//! [`Command`], applying the rules in a fixed order:
//!
//! 1. scheduled perturbations whose trigger holds fire ([`crate::perturbation`]);
//! 2. unless a perturbation holds it still, the end-effector moves: the displacement is clipped to
//!    the speed limit and the arm's reach, and stopped by fixed objects ([`crate::rules::reach`]);
//! 3. contact pushes movable objects, which walls and other objects stop ([`crate::rules::push`]);
//! 4. buttons under the end-effector are pressed or let up ([`crate::rules::press`]);
//! 5. the gripper moves towards the commanded openness; closing grasps, opening releases
//!    ([`crate::rules::grasp`], [`crate::rules::release`]);
//! 6. food heats or cools ([`crate::rules::heat`]).
//!
//! A step allocates nothing: events go to a buffer that the next step clears.

use nalgebra::{Vector2, Vector3};

use crate::command::Command;
use crate::end_effector::EndEffector;
use crate::event::Event;
use crate::noise::Noise;
use crate::object::{Object, ObjectId, Support};
use crate::observation::{Attributes, ObjectObservation, Observation};
use crate::perturbation::{ArmedSchedule, Schedule};
use crate::rules;
use crate::scene::{Arm, Heat, Scene, Table, highest_support};

/// A simulated table-top world built from a [`Scene`].
#[derive(Debug, Clone)]
pub struct World {
    pub(crate) time_step: f64,
    pub(crate) steps: u64,
    pub(crate) table: Table,
    pub(crate) robot: Arm,
    pub(crate) heat: Heat,
    pub(crate) ee: EndEffector,
    pub(crate) objects: Vec<Object>,
    pub(crate) noise: Noise,
    pub(crate) events: Vec<Event>,
    pub(crate) schedule: ArmedSchedule,
    pub(crate) phase: Option<String>,
    pub(crate) phase_started: f64,
}

impl World {
    /// A world in the scene's initial state; `seed` drives the sensor noise.
    pub fn new(scene: &Scene, seed: u64) -> World {
        let robot = scene.robot;
        World {
            time_step: scene.time_step,
            steps: 0,
            table: scene.table,
            robot,
            heat: scene.heat,
            ee: EndEffector {
                position: Vector3::from(robot.start),
                openness: robot.openness,
                attached: None,
                attached_offset: Vector3::zeros(),
                held_until: f64::NEG_INFINITY,
            },
            objects: scene.objects.clone(),
            noise: Noise::new(scene.sensing.position_noise, seed),
            events: Vec::with_capacity(32),
            schedule: ArmedSchedule::default(),
            phase: None,
            phase_started: 0.0,
        }
    }

    /// Advances the world by one time step under `command`; returns what happened during it.
    pub fn step(&mut self, command: &Command) -> &[Event] {
        self.events.clear();
        self.fire_due_perturbations();
        if self.time() >= self.ee.held_until {
            rules::reach::move_end_effector(self, command.displacement);
            rules::push::resolve_contacts(self);
            rules::press::update(self);
            self.drive_gripper(command.openness);
        }
        self.carry_attached();
        rules::heat::update(self);
        self.steps += 1;
        &self.events
    }

    /// Applies a perturbation now (outside any schedule); returns the events it caused.
    pub fn apply(&mut self, perturbation: &crate::perturbation::Perturbation) -> &[Event] {
        self.events.clear();
        self.apply_perturbation(perturbation);
        &self.events
    }

    /// Installs a perturbation schedule (replacing any previous one); its entries fire during
    /// later steps, each once.
    pub fn set_schedule(&mut self, schedule: Schedule) {
        self.schedule = ArmedSchedule::new(schedule, self.phase.as_deref());
    }

    /// Tells the world which action is running (e.g. `grasp`), so that schedule entries triggered
    /// by "an action has run for T seconds" can fire. Setting the same label again keeps the
    /// phase's start time; `None` ends the phase.
    pub fn set_phase(&mut self, label: Option<&str>) {
        if self.phase.as_deref() == label {
            return;
        }
        self.phase = label.map(str::to_owned);
        self.phase_started = self.time();
        self.schedule.set_phase(label);
    }

    /// The running phase's label.
    pub fn phase(&self) -> Option<&str> {
        self.phase.as_deref()
    }

    /// Sensed state: positions with the scene's motion-capture noise (each call draws fresh
    /// noise), the gripper, attributes and supports.
    pub fn observe(&mut self) -> Observation {
        let mut out = Observation::default();
        self.observe_into(&mut out);
        out
    }

    /// [`World::observe`] into an existing observation, reusing its buffers.
    pub fn observe_into(&mut self, out: &mut Observation) {
        out.time = self.time();
        out.end_effector = self.noise.perturb(self.ee.position);
        out.openness = self.ee.openness;
        out.attached = self.ee.attached;
        out.objects.truncate(self.objects.len());
        for (i, o) in self.objects.iter().enumerate() {
            let observed = ObjectObservation {
                id: ObjectId(i as u16),
                name: o.name.clone(),
                kind: o.kind,
                position: self.noise.perturb(o.position),
                support: o.support,
                attributes: attributes_of(o),
            };
            match out.objects.get_mut(i) {
                Some(slot) => *slot = observed,
                None => out.objects.push(observed),
            }
        }
    }

    /// Seconds since the start (steps × time step, so it never drifts).
    pub fn time(&self) -> f64 {
        self.steps as f64 * self.time_step
    }

    /// Steps taken so far.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// The fixed time step, seconds.
    pub fn time_step(&self) -> f64 {
        self.time_step
    }

    /// The end-effector's true state.
    pub fn end_effector(&self) -> &EndEffector {
        &self.ee
    }

    /// The objects' true state, in scene order.
    pub fn objects(&self) -> &[Object] {
        &self.objects
    }

    /// One object's true state. Ids come from this world's scene ([`World::object_id`],
    /// [`crate::Scene::object_id`]); an id from a scene with fewer objects panics.
    pub fn object(&self, id: ObjectId) -> &Object {
        &self.objects[id.index()]
    }

    /// The id of the object of that name.
    pub fn object_id(&self, name: &str) -> Option<ObjectId> {
        crate::scene::find(&self.objects, name)
    }

    /// The table.
    pub fn table(&self) -> &Table {
        &self.table
    }

    /// The arm's parameters.
    pub fn robot(&self) -> &Arm {
        &self.robot
    }

    /// The current standard deviation of the position noise, metres.
    pub fn position_noise(&self) -> f64 {
        self.noise.sigma
    }

    /// Events of the last step (or of the last [`World::apply`]).
    pub fn events(&self) -> &[Event] {
        &self.events
    }

    /// Whether `contents` lies (directly) in or on `holder`.
    pub fn rests_on(&self, contents: ObjectId, holder: ObjectId) -> bool {
        self.objects[contents.index()].support == Support::Object(holder)
    }

    /// Moves the gripper towards `target` at its rate; the grasp and release rules act on the
    /// crossing of the open threshold.
    fn drive_gripper(&mut self, target: f64) {
        if !target.is_finite() {
            return;
        }
        let target = target.clamp(0.0, 100.0);
        let was_open = self.ee.is_open();
        let max = self.robot.gripper_rate * self.time_step;
        let delta = (target - self.ee.openness).clamp(-max, max);
        self.ee.openness = (self.ee.openness + delta).clamp(0.0, 100.0);
        let open = self.ee.is_open();
        if was_open && !open {
            rules::grasp::close(self);
        } else if !was_open && open {
            rules::release::open(self);
        }
    }

    /// The held object follows the end-effector rigidly, with what rests in it (a carried pan's
    /// croissant).
    pub(crate) fn carry_attached(&mut self) {
        if let Some(id) = self.ee.attached {
            let delta =
                self.ee.position + self.ee.attached_offset - self.objects[id.index()].position;
            self.translate_with_contents(id, delta);
        }
    }

    /// Moves `id` by `delta`, carrying whatever rests on it (directly or through others).
    pub(crate) fn translate_with_contents(&mut self, id: ObjectId, delta: Vector3<f64>) {
        for j in 0..self.objects.len() {
            if self.is_above_in_chain(ObjectId(j as u16), id) {
                self.objects[j].position += delta;
            }
        }
    }

    /// Puts object `id` to rest at `xy` on the highest support there (else the table), carrying
    /// its contents; returns the new support.
    pub(crate) fn settle_at(&mut self, id: ObjectId, xy: Vector2<f64>) -> Support {
        let below =
            highest_support(&self.objects, xy, |j| !self.is_above_in_chain(ObjectId(j as u16), id));
        let z = match below {
            Some(s) => {
                let p = &self.objects[s.index()];
                p.position.z + p.shape.support_height()
            }
            None => self.table.top,
        };
        let delta = Vector3::new(xy.x, xy.y, z) - self.objects[id.index()].position;
        self.translate_with_contents(id, delta);
        let support = below.map_or(Support::Table, Support::Object);
        self.objects[id.index()].support = support;
        support
    }

    /// Whether `j` is `id` itself or rests (directly or through others) on `id`.
    pub(crate) fn is_above_in_chain(&self, j: ObjectId, id: ObjectId) -> bool {
        let mut current = j;
        for _ in 0..=self.objects.len() {
            if current == id {
                return true;
            }
            match self.objects[current.index()].support {
                Support::Object(s) => current = s,
                _ => return false,
            }
        }
        false
    }
}

pub(crate) fn attributes_of(o: &Object) -> Attributes {
    use crate::object::Kind;
    Attributes {
        temperature: o.temperature,
        lit: (o.kind == Kind::Stove).then_some(o.lit),
        pressed: (o.kind == Kind::Button).then_some(o.pressed),
    }
}
