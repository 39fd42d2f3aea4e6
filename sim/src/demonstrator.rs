//! The scripted teacher: demonstrates each skill the way a person moves the arm kinesthetically,
//! executed in the [`World`] so that what is recorded is what the world did.
//!
//! A demonstration is a chain of minimum-jerk segments (x(s) = a + (b − a)(10s³ − 15s⁴ + 6s⁵))
//! through approach points placed relative to the skill's reference object, sampled at the scene's
//! time step (50 Hz). Each demonstration is a different "person": its own speed (0.12–0.20 m/s
//! on average), approach heights and via-point offsets (about 1 cm), and a small tremor
//! (low-pass filtered, about 0.5 mm). Grasp and press start from a pose drawn in the scene's
//! start region (20–40 cm above the table, paper 4.2.3); release starts where the (unrecorded)
//! grasp before it ended; set starts from the start region and glides down to the side along
//! its axis; push starts where a set leaves the end-effector (at the object's side at push
//! height, 0.5–3 cm short and up to 1.5 cm off its axis), lines up and pushes straight. In a
//! scene with several blocks (the maze teaching scene) push and set take them in turn by
//! demonstration index.
//!
//! # What is recorded
//!
//! Each sample holds the time, the end-effector position and every object's position as the
//! motion capture gives them (the scene's noise; rounded to 10 µm), the gripper openness, and:
//!
//! - objects: every object that is not a wall, by name, plus **`target`**: the position of the
//!   demonstrated skill's reference object (the croissant for grasp, the receiving container for
//!   release, the button for press, the pushed block for push and set), so that one skill can be
//!   learned from demonstrations with different reference objects (release into the pan and
//!   into the dish);
//! - states (kitchen-like scenes only): **`grasped`** `true`/`false` (a food is attached),
//!   **`temperature`** `cold`/`warm`/`hot` (of the scene's first food), **`stove`** `on`/`off`
//!   (the first stove the button controls). Scenes without food or button record no states.
//!
//! # Skills and effect labels
//!
//! | skill | reference | effect label | variants (alternating by demo index) |
//! |---|---|---|---|
//! | `press` | button | `pressed` | stove off -> on, then on -> off |
//! | `grasp` | food | `from-dish`, `from-pan` | from the dish (food cold, stove off), from the pan (food hot, stove on) |
//! | `grasp-from-dish`, `grasp-from-pan` | food | `from-dish` / `from-pan` | one variant only |
//! | `release` | container | `into-pan`, `into-dish` | into the pan (food cold, stove on), into the dish (food hot, stove on) |
//! | `release-into-pan`, `release-into-dish` | container | `into-pan` / `into-dish` | one variant only |
//! | `push-left`, `push-right`, `push-far`, `push-close` | block | `pushed-left`, ... | one cell (the grid's) or 15 cm |
//! | `set-left`, `set-right`, `set-front`, `set-back` | block | `at-left`, ... | |
//!
//! Directions: far +x, close −x, left +y, right −y; the front of an object is its −x side.
//! Release lifts the food 10 cm clear of the highest rim before moving over the target.

use std::collections::BTreeMap;

use nalgebra::{Vector2, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use skills::{Demonstration, Sample};

use crate::command::Command;
use crate::error::Error;
use crate::noise::standard_normal;
use crate::object::{Kind, ObjectId, Support, Temperature};
use crate::observation::Observation;
use crate::perturbation::{Perturbation, Placement};
use crate::scene::Scene;
use crate::shape::Shape;
use crate::world::World;

/// The object name under which every sample records the skill's reference object.
pub const TARGET: &str = "target";

/// The skills the teacher can demonstrate (see [`DemoSkill::parse`] for their names).
pub const DEMO_SKILLS: [&str; 15] = [
    "press",
    "grasp",
    "grasp-from-dish",
    "grasp-from-pan",
    "release",
    "release-into-pan",
    "release-into-dish",
    "push-left",
    "push-right",
    "push-far",
    "push-close",
    "set-left",
    "set-right",
    "set-front",
    "set-back",
];

/// A direction on the table plane (robot base frame).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    /// +y
    Left,
    /// −y
    Right,
    /// +x, away from the robot
    Far,
    /// −x, towards the robot
    Close,
}

impl Direction {
    /// The unit vector on the table plane.
    pub fn unit(self) -> Vector2<f64> {
        match self {
            Direction::Left => Vector2::new(0.0, 1.0),
            Direction::Right => Vector2::new(0.0, -1.0),
            Direction::Far => Vector2::new(1.0, 0.0),
            Direction::Close => Vector2::new(-1.0, 0.0),
        }
    }

    fn name(self) -> &'static str {
        match self {
            Direction::Left => "left",
            Direction::Right => "right",
            Direction::Far => "far",
            Direction::Close => "close",
        }
    }

    /// The side of an object named after this direction for `set-*`: left (+y), right (−y),
    /// back (+x), front (−x).
    fn side_name(self) -> &'static str {
        match self {
            Direction::Left => "left",
            Direction::Right => "right",
            Direction::Far => "back",
            Direction::Close => "front",
        }
    }
}

/// Which container a grasp or release variant uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Vessel {
    Dish,
    Pan,
}

impl Vessel {
    fn name(self) -> &'static str {
        match self {
            Vessel::Dish => "dish",
            Vessel::Pan => "pan",
        }
    }
}

/// A skill to demonstrate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DemoSkill {
    /// Press the button (alternately switching its stove on and off).
    Press,
    /// Grasp the food from this container, or alternately from the dish and the pan.
    Grasp(Option<Vessel>),
    /// Release the held food into this container, or alternately into the pan and the dish.
    Release(Option<Vessel>),
    /// Push the block one cell in this direction, the end-effector starting at the opposite side.
    Push(Direction),
    /// Put the end-effector at this side of the block (`Far` = back, `Close` = front).
    Set(Direction),
}

impl DemoSkill {
    /// Parses one of [`DEMO_SKILLS`].
    pub fn parse(name: &str) -> Result<DemoSkill, Error> {
        let direction = |d: &str| match d {
            "left" => Some(Direction::Left),
            "right" => Some(Direction::Right),
            "far" | "back" => Some(Direction::Far),
            "close" | "front" => Some(Direction::Close),
            _ => None,
        };
        let skill = match name {
            "press" => Some(DemoSkill::Press),
            "grasp" => Some(DemoSkill::Grasp(None)),
            "grasp-from-dish" => Some(DemoSkill::Grasp(Some(Vessel::Dish))),
            "grasp-from-pan" => Some(DemoSkill::Grasp(Some(Vessel::Pan))),
            "release" => Some(DemoSkill::Release(None)),
            "release-into-pan" => Some(DemoSkill::Release(Some(Vessel::Pan))),
            "release-into-dish" => Some(DemoSkill::Release(Some(Vessel::Dish))),
            _ => {
                if let Some(d) =
                    name.strip_prefix("push-").filter(|d| *d != "back" && *d != "front")
                {
                    direction(d).map(DemoSkill::Push)
                } else if let Some(d) =
                    name.strip_prefix("set-").filter(|d| *d != "far" && *d != "close")
                {
                    direction(d).map(DemoSkill::Set)
                } else {
                    None
                }
            }
        };
        skill.ok_or_else(|| Error::UnknownName {
            what: "demonstrable skill",
            name: name.to_owned(),
            known: DEMO_SKILLS.join(", "),
        })
    }

    /// The skill's name, as [`DemoSkill::parse`] reads it.
    pub fn name(&self) -> String {
        match self {
            DemoSkill::Press => "press".to_owned(),
            DemoSkill::Grasp(None) => "grasp".to_owned(),
            DemoSkill::Grasp(Some(v)) => format!("grasp-from-{}", v.name()),
            DemoSkill::Release(None) => "release".to_owned(),
            DemoSkill::Release(Some(v)) => format!("release-into-{}", v.name()),
            DemoSkill::Push(d) => format!("push-{}", d.name()),
            DemoSkill::Set(d) => format!("set-{}", d.side_name()),
        }
    }
}

/// One recorded demonstration with what is needed to replay it.
#[derive(Debug, Clone)]
pub struct Recording {
    /// The demonstration as recorded (origin: `<skill>-<index>`).
    pub demonstration: Demonstration,
    /// The world at the first sample, after the (unrecorded) setup: replaying the recorded
    /// movement open-loop from it reproduces the demonstration.
    pub initial: World,
    /// The world after the last sample.
    pub last: World,
    /// The reference object.
    pub reference: ObjectId,
}

/// Records `count` demonstrations of `skill` in `scene`; demonstration `i` is drawn from
/// `seed` and `i` only, so the same arguments give the same bytes. Each is checked to have
/// produced its effect in the world.
pub fn demonstrate(
    scene: &Scene,
    skill: DemoSkill,
    count: usize,
    seed: u64,
) -> Result<Vec<Recording>, Error> {
    (0..count).map(|index| demonstrate_one(scene, skill, index, seed)).collect()
}

/// The file name demonstration `index` of `skill` is written to: `<skill>-<index>.mcap`.
pub fn demo_file_name(skill: DemoSkill, index: usize) -> String {
    format!("{}-{index}.mcap", skill.name())
}

/// A demonstration's own random stream: a SplitMix64 step over (seed, index) so that streams of
/// neighbouring seeds or indices are unrelated.
fn demo_seed(seed: u64, index: usize) -> u64 {
    let mut z = seed ^ (index as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The person of one demonstration: speed, tremor and path variation.
#[derive(Debug, Clone)]
struct Teacher {
    rng: ChaCha8Rng,
    /// Mean speed of a segment, m/s.
    speed: f64,
    /// Standard deviation of the tremor, metres.
    tremor: f64,
    tremor_state: Vector3<f64>,
}

impl Teacher {
    fn new(seed: u64) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let speed = rng.random_range(0.12..=0.20);
        let tremor = rng.random_range(0.0003..=0.0007);
        Self { rng, speed, tremor, tremor_state: Vector3::zeros() }
    }

    fn uniform(&mut self, low: f64, high: f64) -> f64 {
        self.rng.random_range(low..=high)
    }

    /// A via-point offset on the table plane of about `scale` metres.
    fn jitter(&mut self, scale: f64) -> Vector3<f64> {
        Vector3::new(self.uniform(-scale, scale), self.uniform(-scale, scale), 0.0)
    }

    fn tremor(&mut self) -> Vector3<f64> {
        // AR(1) low-pass: a slow wobble rather than white noise.
        let white = Vector3::new(
            standard_normal(&mut self.rng),
            standard_normal(&mut self.rng),
            standard_normal(&mut self.rng),
        ) * self.tremor;
        self.tremor_state = self.tremor_state * 0.85 + white * 0.527; // keeps σ ≈ tremor
        self.tremor_state
    }
}

/// One piece of a scripted movement.
#[derive(Debug, Clone, Copy)]
enum Move {
    /// Minimum-jerk to this point with the gripper at this openness.
    To(Vector3<f64>, f64),
    /// Stay for this many seconds with the gripper driven to this openness.
    Dwell(f64, f64),
}

/// Runs the moves in the world (recording samples when `record` is given).
fn perform(
    world: &mut World,
    teacher: &mut Teacher,
    moves: &[Move],
    mut record: Option<&mut Recorder>,
) {
    let dt = world.time_step();
    for m in moves {
        let (from, to, duration, target_openness) = match *m {
            Move::To(to, o) => {
                let from = world.end_effector().position();
                let distance = (to - from).norm();
                let duration = (distance / teacher.speed).clamp(0.4, 6.0);
                (from, to, duration, o)
            }
            Move::Dwell(seconds, o) => {
                let p = world.end_effector().position();
                (p, p, seconds, o)
            }
        };
        let openness = target_openness.clamp(0.0, 100.0);
        let steps = (duration / dt).ceil().max(1.0) as usize;
        for k in 1..=steps {
            let s = k as f64 / steps as f64;
            let blend = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
            let desired = from + (to - from) * blend + teacher.tremor();
            let d = desired - world.end_effector().position();
            world.step(&Command::new(d, openness));
            if let Some(r) = record.as_deref_mut() {
                r.sample(world);
            }
        }
    }
}

/// Collects samples from the world's observations.
#[derive(Debug)]
struct Recorder {
    start: f64,
    reference: ObjectId,
    samples: Vec<Sample>,
    observation: Observation,
    food: Option<ObjectId>,
    stove: Option<ObjectId>,
}

impl Recorder {
    fn new(world: &World, reference: ObjectId) -> Self {
        let food = world.objects().iter().position(|o| o.kind() == Kind::Food);
        let stove = world
            .objects()
            .iter()
            .find(|o| o.kind() == Kind::Button && !o.controls().is_empty())
            .map(|b| b.controls()[0]);
        Self {
            start: world.time(),
            reference,
            samples: Vec::new(),
            observation: Observation::default(),
            food: food.map(|i| ObjectId(i as u16)),
            stove,
        }
    }

    fn sample(&mut self, world: &mut World) {
        world.observe_into(&mut self.observation);
        let obs = &self.observation;
        let mut objects = BTreeMap::new();
        for o in &obs.objects {
            if o.kind != Kind::Wall {
                objects.insert(o.name.to_string(), round_position(o.position));
            }
        }
        let target = round_position(obs.objects[self.reference.index()].position);
        objects.insert(TARGET.to_owned(), target);
        let mut states = BTreeMap::new();
        if let Some(food) = self.food {
            let grasped = obs.attached.is_some_and(|a| obs.objects[a.index()].kind == Kind::Food);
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
fn round_position(p: Vector3<f64>) -> Vector3<f64> {
    p.map(|v| (v * 1e5).round() / 1e5)
}

/// Times rounded to the microsecond so that steps × dt prints identically everywhere.
fn round_time(t: f64) -> f64 {
    (t * 1e6).round() / 1e6
}

fn need(scene: &Scene, skill: DemoSkill, name: &str) -> Result<ObjectId, Error> {
    scene.object_id(name).ok_or_else(|| Error::Demonstrator {
        skill: skill.name(),
        scene: scene.name().to_owned(),
        reason: format!("the scene has no object `{name}`"),
    })
}

fn need_kind(scene: &Scene, skill: DemoSkill, kind: Kind) -> Result<ObjectId, Error> {
    scene.objects().iter().position(|o| o.kind() == kind).map(|i| ObjectId(i as u16)).ok_or_else(
        || Error::Demonstrator {
            skill: skill.name(),
            scene: scene.name().to_owned(),
            reason: format!("the scene has no {}", kind.as_str()),
        },
    )
}

fn random_start(scene: &Scene, teacher: &mut Teacher) -> Vector3<f64> {
    let r = scene.start_region();
    Vector3::new(
        teacher.uniform(r.min[0], r.max[0]),
        teacher.uniform(r.min[1], r.max[1]),
        teacher.uniform(r.min[2], r.max[2]),
    )
}

/// Moves the end-effector to `p` without recording (the setup before a demonstration).
fn place_end_effector(world: &mut World, p: Vector3<f64>) {
    let by = p - world.end_effector().position();
    world.apply(&Perturbation::DisplaceEndEffector { by });
}

fn demonstrate_one(
    scene: &Scene,
    skill: DemoSkill,
    index: usize,
    seed: u64,
) -> Result<Recording, Error> {
    let stream = demo_seed(seed, index);
    let mut teacher = Teacher::new(stream);
    let mut world = World::new(scene, stream ^ 0x5EED);
    let failed = |reason: String| Error::DemonstrationFailed { skill: skill.name(), index, reason };
    let (reference, moves, check, effect): (ObjectId, Vec<Move>, Check, String) = match skill {
        DemoSkill::Press => {
            let button = need_kind(scene, skill, Kind::Button)?;
            let b = world.object(button).clone();
            let Shape::Button { travel, .. } = *b.shape() else {
                return Err(failed("the button has no button shape".to_owned()));
            };
            let stove = b.controls().first().copied();
            if !index.is_multiple_of(2)
                && let Some(stove) = stove
            {
                world.apply(&Perturbation::SwitchStove { stove, lit: true });
            }
            let (xy, top) = (b.position().xy(), b.top());
            let r = world.robot().radius;
            place_end_effector(&mut world, random_start(scene, &mut teacher));
            let above = teacher.uniform(0.07, 0.11);
            let j = teacher.jitter(0.004);
            let at = Vector3::new(xy.x, xy.y, 0.0) + j;
            let moves = vec![
                Move::To(at + Vector3::new(0.0, 0.0, top + above), 100.0),
                Move::To(at + Vector3::new(0.0, 0.0, top - travel - 0.006 + r), 100.0),
                Move::Dwell(teacher.uniform(0.15, 0.3), 100.0),
                Move::To(at + Vector3::new(0.0, 0.0, top + teacher.uniform(0.08, 0.12)), 100.0),
            ];
            let lit_before = stove.map(|s| world.object(s).is_lit());
            (button, moves, Check::Toggled(stove, lit_before), "pressed".to_owned())
        }
        DemoSkill::Grasp(vessel) => {
            let vessel =
                vessel.unwrap_or(if index.is_multiple_of(2) { Vessel::Dish } else { Vessel::Pan });
            let food = need_kind(scene, skill, Kind::Food)?;
            let container = need(scene, skill, vessel.name())?;
            prepare_food(&mut world, scene, skill, food, container, vessel)?;
            place_end_effector(&mut world, random_start(scene, &mut teacher));
            let moves = grasp_moves(&world, &mut teacher, food);
            (food, moves, Check::Holding(food), format!("from-{}", vessel.name()))
        }
        DemoSkill::Release(vessel) => {
            let vessel =
                vessel.unwrap_or(if index.is_multiple_of(2) { Vessel::Pan } else { Vessel::Dish });
            let food = need_kind(scene, skill, Kind::Food)?;
            let into = need(scene, skill, vessel.name())?;
            let from_vessel = match vessel {
                Vessel::Pan => Vessel::Dish,
                Vessel::Dish => Vessel::Pan,
            };
            let from = need(scene, skill, from_vessel.name())?;
            prepare_food(&mut world, scene, skill, food, from, from_vessel)?;
            // The pan is preheated before anything goes into it (the PDDL's cookware rule).
            if let Some(stove) = stove_under(&world, into) {
                world.apply(&Perturbation::SwitchStove { stove, lit: true });
            }
            // The grasp before the release, unrecorded.
            place_end_effector(&mut world, random_start(scene, &mut teacher));
            let grasp = grasp_moves(&world, &mut teacher, food);
            perform(&mut world, &mut teacher, &grasp, None);
            if world.end_effector().attached() != Some(food) {
                return Err(failed("the setup grasp did not take hold of the food".to_owned()));
            }
            let moves = release_moves(&world, &mut teacher, food, into);
            (into, moves, Check::RestsIn(food, into), format!("into-{}", vessel.name()))
        }
        DemoSkill::Push(direction) => {
            let block = teaching_block(scene, skill, index)?;
            let distance = scene.grid().map_or(0.15, |g| g.cell);
            let cell = free_cell(&world, scene, skill, block, direction, &mut teacher, true)?;
            world.apply(&Perturbation::MoveObject { object: block, to: Placement::At(cell) });
            let centre = world.object(block).position();
            let u2 = direction.unit();
            let u = Vector3::new(u2.x, u2.y, 0.0);
            let across = Vector3::new(-u2.y, u2.x, 0.0);
            let height = push_height(&world, block);
            // The end-effector's centre when its face touches the block.
            let contact = half_extent(&world, block, u2) + world.robot().radius;
            // The hand starts where a set leaves it, never exactly: 0.5–3 cm short of the
            // block, up to 1.5 cm off its axis, ±0.5 cm in height. The person first lines the
            // hand up with the block's centre, just short of it, then pushes straight through,
            // then eases off.
            let gap = teacher.uniform(0.005, 0.03);
            let start = Vector3::new(centre.x, centre.y, height) - u * (contact + gap)
                + across * teacher.uniform(-0.015, 0.015)
                + Vector3::new(0.0, 0.0, teacher.uniform(-0.005, 0.005));
            place_end_effector(&mut world, start);
            let short = teacher.uniform(0.002, 0.006);
            let line = Vector3::new(centre.x, centre.y, height) - u * (contact + short);
            let amount = distance + teacher.uniform(-0.004, 0.004);
            let end = line + u * (short + amount);
            let moves = vec![
                Move::Dwell(teacher.uniform(0.1, 0.3), 100.0),
                Move::To(line, 100.0),
                Move::To(end, 100.0),
                Move::To(end - u * teacher.uniform(0.005, 0.015), 100.0),
            ];
            let before = world.object(block).position();
            (
                block,
                moves,
                Check::Moved(block, before, direction.unit() * amount),
                format!("pushed-{}", direction.name()),
            )
        }
        DemoSkill::Set(direction) => {
            let block = teaching_block(scene, skill, index)?;
            let cell = free_cell(&world, scene, skill, block, direction, &mut teacher, false)?;
            world.apply(&Perturbation::MoveObject { object: block, to: Placement::At(cell) });
            place_end_effector(&mut world, random_start(scene, &mut teacher));
            let (side, height) = side_point(&world, block, direction.unit(), &mut teacher);
            let u = Vector3::new(direction.unit().x, direction.unit().y, 0.0);
            // Over to 6–10 cm beyond the side at a safe height, then down a straight glide to
            // the side at push height: the hand is never over the block below its top, comes
            // in along the axis the push will follow, and never sweeps the walls (lower than
            // push height).
            let out = side + u * teacher.uniform(0.06, 0.10);
            let safe = safe_height(&world) + teacher.uniform(0.03, 0.06);
            let start = world.end_effector().position();
            let moves = vec![
                Move::To(Vector3::new(start.x, start.y, start.z.max(safe)), 100.0),
                Move::To(Vector3::new(out.x, out.y, safe), 100.0),
                Move::To(Vector3::new(side.x, side.y, height), 100.0),
            ];
            let before = world.object(block).position();
            (
                block,
                moves,
                Check::AtSide(block, before, Vector3::new(side.x, side.y, height)),
                format!("at-{}", direction.side_name()),
            )
        }
    };

    let initial = world.clone();
    let mut recorder = Recorder::new(&world, reference);
    recorder.sample(&mut world);
    perform(&mut world, &mut teacher, &moves, Some(&mut recorder));
    check.verify(&world).map_err(failed)?;
    let demonstration =
        Demonstration::new(effect, recorder.samples, format!("{}-{index}", skill.name()))?;
    Ok(Recording { demonstration, initial, last: world, reference })
}

/// What a demonstration must have achieved.
#[derive(Debug, Clone, Copy)]
enum Check {
    Toggled(Option<ObjectId>, Option<bool>),
    Holding(ObjectId),
    RestsIn(ObjectId, ObjectId),
    Moved(ObjectId, Vector3<f64>, Vector2<f64>),
    AtSide(ObjectId, Vector3<f64>, Vector3<f64>),
}

impl Check {
    fn verify(&self, world: &World) -> Result<(), String> {
        match *self {
            Check::Toggled(Some(stove), Some(before)) => {
                let after = world.object(stove).is_lit();
                if after == before {
                    return Err(format!("{} did not switch", world.object(stove).name()));
                }
            }
            Check::Toggled(..) => {}
            Check::Holding(food) => {
                if world.end_effector().attached() != Some(food) {
                    return Err(format!("{} is not held", world.object(food).name()));
                }
            }
            Check::RestsIn(food, into) => {
                if !world.rests_on(food, into) {
                    return Err(format!(
                        "{} does not rest in {}",
                        world.object(food).name(),
                        world.object(into).name()
                    ));
                }
            }
            Check::Moved(block, before, by) => {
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
            Check::AtSide(block, before, side) => {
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

/// Puts the food in `container` at the temperature the variant needs: cold in the dish with the
/// stove off; hot in the pan (heated there on the lit stove, unrecorded).
fn prepare_food(
    world: &mut World,
    scene: &Scene,
    skill: DemoSkill,
    food: ObjectId,
    container: ObjectId,
    vessel: Vessel,
) -> Result<(), Error> {
    if !world.rests_on(food, container) {
        world.apply(&Perturbation::MoveObject { object: food, to: Placement::Onto(container) });
    }
    if vessel == Vessel::Pan {
        let stove = stove_under(world, container).ok_or_else(|| Error::Demonstrator {
            skill: skill.name(),
            scene: scene.name().to_owned(),
            reason: format!("`{}` stands on no stove", world.object(container).name()),
        })?;
        world.apply(&Perturbation::SwitchStove { stove, lit: true });
        let heat = scene.heat();
        let steps = ((heat.warm_after + heat.hot_after) / world.time_step()).ceil() as usize + 2;
        let openness = world.end_effector().openness();
        for _ in 0..steps {
            world.step(&Command::hold(openness));
        }
    }
    Ok(())
}

fn stove_under(world: &World, container: ObjectId) -> Option<ObjectId> {
    match world.object(container).support() {
        Support::Object(s) if world.object(s).kind() == Kind::Stove => Some(s),
        _ => None,
    }
}

fn grasp_moves(world: &World, teacher: &mut Teacher, food: ObjectId) -> Vec<Move> {
    let c = world.object(food).centre();
    let j = teacher.jitter(0.006);
    let via = teacher.jitter(0.015);
    let above = teacher.uniform(0.09, 0.14);
    let lift = teacher.uniform(0.12, 0.18);
    vec![
        Move::To(c + via + Vector3::new(0.0, 0.0, above), 100.0),
        Move::To(c + j, 100.0),
        Move::Dwell(teacher.uniform(0.3, 0.45), 0.0),
        Move::To(c + j + Vector3::new(0.0, 0.0, lift), 0.0),
    ]
}

/// The highest rim, block or wall top in the scene.
fn safe_height(world: &World) -> f64 {
    world
        .objects()
        .iter()
        .filter(|o| o.kind() != Kind::Food)
        .map(|o| o.top())
        .fold(world.table().top, f64::max)
}

fn release_moves(
    world: &World,
    teacher: &mut Teacher,
    food: ObjectId,
    into: ObjectId,
) -> Vec<Move> {
    let held = world.object(food);
    let offset = held.position() - world.end_effector().position();
    // The food's base 10 cm (or more) above the highest rim on the way.
    let clear = safe_height(world) + teacher.uniform(0.10, 0.14) - offset.z;
    let target = world.object(into);
    let floor = target.position().z + target.shape().support_height();
    let over = target.position() + teacher.jitter(0.008) - Vector3::new(offset.x, offset.y, 0.0);
    let drop = floor + teacher.uniform(0.008, 0.02) - offset.z;
    let start = world.end_effector().position();
    vec![
        Move::To(Vector3::new(start.x, start.y, start.z.max(clear)), 0.0),
        Move::To(Vector3::new(over.x, over.y, clear), 0.0),
        Move::To(Vector3::new(over.x, over.y, drop), 0.0),
        Move::Dwell(teacher.uniform(0.3, 0.45), 100.0),
        Move::To(Vector3::new(over.x, over.y, drop + teacher.uniform(0.10, 0.15)), 100.0),
    ]
}

/// Half the block's extent along `u` (a unit axis).
fn half_extent(world: &World, block: ObjectId, u: Vector2<f64>) -> f64 {
    match world.object(block).shape().footprint() {
        crate::shape::Footprint::Circle(r) => r,
        crate::shape::Footprint::Rect(h) => (h.x * u.x).abs() + (h.y * u.y).abs(),
    }
}

/// The point at the block's side along `u`, 1–2.5 cm clear of it and up to 5 mm off its axis,
/// at push height; and that height.
fn side_point(
    world: &World,
    block: ObjectId,
    u: Vector2<f64>,
    teacher: &mut Teacher,
) -> (Vector3<f64>, f64) {
    let o = world.object(block);
    let gap = teacher.uniform(0.01, 0.025);
    let d = half_extent(world, block, u) + world.robot().radius + gap;
    let height = push_height(world, block);
    let xy = o.position().xy() + u * d + Vector2::new(-u.y, u.x) * teacher.uniform(-0.005, 0.005);
    (Vector3::new(xy.x, xy.y, height), height)
}

/// The height the end-effector pushes a block at: 4 cm above its base, or 2 cm below its top
/// for a lower block (low enough to push it, high enough to pass over a maze's 2 cm walls).
fn push_height(world: &World, block: ObjectId) -> f64 {
    let o = world.object(block);
    let h = o.shape().height();
    o.position().z + (h - 0.02).min(0.04).max(h * 0.4)
}

/// The block a maze demonstration uses: in a scene with several blocks (the teaching scene,
/// with both mazes' objects parked beside the grid) they take turns by demonstration index.
fn teaching_block(scene: &Scene, skill: DemoSkill, index: usize) -> Result<ObjectId, Error> {
    let blocks: Vec<ObjectId> = scene
        .objects()
        .iter()
        .enumerate()
        .filter(|(_, o)| o.kind() == Kind::Block)
        .map(|(i, _)| ObjectId(i as u16))
        .collect();
    match blocks.len() {
        0 => need_kind(scene, skill, Kind::Block),
        n => Ok(blocks[index % n]),
    }
}

/// A cell centre (or, without a grid, the block's own place) where the block can be pushed one
/// cell along `direction` (`push`) or the end-effector set at that side (`set`): no wall in the
/// way, the side and the end reachable.
fn free_cell(
    world: &World,
    scene: &Scene,
    skill: DemoSkill,
    block: ObjectId,
    direction: Direction,
    teacher: &mut Teacher,
    push: bool,
) -> Result<Vector2<f64>, Error> {
    let Some(grid) = scene.grid() else {
        return Ok(world.object(block).position().xy());
    };
    let u = direction.unit();
    let walls: Vec<&crate::object::Object> =
        world.objects().iter().filter(|o| o.kind() == Kind::Wall).collect();
    // A wall in the block's way, and a wall in the end-effector's way at push height (a maze's
    // low walls pass under it).
    let blocked = |p: Vector2<f64>| {
        walls.iter().any(|w| w.shape().footprint().contains(p - w.position().xy()))
    };
    let ee_bottom = push_height(world, block) - world.robot().radius;
    let ee_blocked = |p: Vector2<f64>| {
        walls
            .iter()
            .any(|w| w.top() > ee_bottom && w.shape().footprint().contains(p - w.position().xy()))
    };
    let shoulder = Vector3::from(world.robot().shoulder);
    let reach = world.robot().reach - 0.03;
    let mut candidates = Vec::new();
    for r in 0..grid.rows {
        for c in 0..grid.columns {
            let centre = grid.centre(r, c);
            // The side the end-effector works from: behind the block for a push, at it for a set.
            let side = if push { -u } else { u };
            let boundary = centre + side * (grid.cell / 2.0);
            // The end-effector's way in, at the side (it may come down beyond the grid).
            let mut ok = !ee_blocked(boundary);
            if push {
                let next = centre + u * grid.cell;
                ok &= grid.cell_of(Vector3::new(next.x, next.y, 0.0)).is_some()
                    && !blocked(centre + u * (grid.cell / 2.0));
            }
            let side_xy = centre + side * 0.09;
            ok &= (Vector3::new(side_xy.x, side_xy.y, 0.03) - shoulder).norm() < reach;
            if push {
                let end = centre + u * (grid.cell - 0.09);
                ok &= (Vector3::new(end.x, end.y, 0.03) - shoulder).norm() < reach;
            }
            if ok {
                candidates.push(centre);
            }
        }
    }
    if candidates.is_empty() {
        return Err(Error::Demonstrator {
            skill: skill.name(),
            scene: scene.name().to_owned(),
            reason: "no cell of the grid leaves room for it".to_owned(),
        });
    }
    let k = teacher.rng.random_range(0..candidates.len());
    Ok(candidates[k])
}
