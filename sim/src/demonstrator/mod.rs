//! The scripted teacher: demonstrates each skill the way a person moves the arm kinesthetically,
//! executed in the [`World`] so that what is recorded is what the world did.
//!
//! A demonstration is a chain of minimum-jerk segments (x(s) = a + (b − a)(10s³ − 15s⁴ + 6s⁵))
//! through approach points placed relative to the skill's reference object, sampled at the scene's
//! time step (50 Hz). Each demonstration is a different "person": its own speed (0.12–0.20 m/s
//! on average), approach heights and via-point offsets (about 1 cm), and a small tremor
//! (low-pass filtered, about 0.5 mm). Grasp starts from a pose drawn in the scene's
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
//!   into the dish); and **`held`** in the demonstrations of a taught skill whose setup holds an
//!   object: that object's position, from which a skill bound with `tool:` measures its
//!   relation (`skills::tool_point::TOOL_OBJECT`);
//! - states (kitchen-like scenes only): **`grasped`** `true`/`false` (a food is attached),
//!   **`temperature`** `cold`/`warm`/`hot` (of the scene's first food), **`stove`** `on`/`off`
//!   (the first stove the button controls). Scenes without food or button record no states.
//!
//! # Skills and effect labels
//!
//! | skill | reference | effect label | variants (alternating by demo index) |
//! |---|---|---|---|
//! | `press` (taught: `domains/kitchen/demos/press/teach.yaml`) | button | `switched-on`, `switched-off` | stove off -> on, then on -> off |
//! | `grasp` | food | `from-dish`, `from-pan` | from the dish (food cold, stove off), from the pan (food hot, stove on) |
//! | `grasp-from-dish`, `grasp-from-pan` | food | `from-dish` / `from-pan` | one variant only |
//! | `release` | container | `into-pan`, `into-dish` | into the pan (food cold, stove on), into the dish (food hot, stove on) |
//! | `release-into-pan`, `release-into-dish` | container | `into-pan` / `into-dish` | one variant only |
//! | `push-left`, `push-right`, `push-far`, `push-close` | block | `pushed-left`, ... | one cell (the grid's) or 15 cm |
//! | `set-left`, `set-right`, `set-front`, `set-back` | block | `at-left`, ... | |
//!
//! Directions: far +x, close −x, left +y, right −y; the front of an object is its −x side.
//! Release lifts the food 10 cm clear of the highest rim before moving over the target.
//!
//! # Files
//!
//! A skill can also be taught by a teaching file (`teach_file.rs`, performed by `taught.rs`): a
//! new skill needs no Rust, and the press skill is taught that way (its file reproduces the
//! script it replaced byte for byte). The built-in scripts compute their points from the
//! scene's shapes (rim heights, free maze cells), which a file cannot say: one file per skill
//! script (`grasp.rs`, `release.rs`, `push.rs`, `set.rs`), each returning the `Script` of
//! one demonstration; `teacher.rs` holds the person and the
//! minimum-jerk execution, `recorder.rs` the sampling, `expected_effect.rs` the check of the
//! outcome, `setup.rs` and `block.rs` what several scripts share.

mod block;
mod demo_skill;
mod expected_effect;
mod grasp;
mod push;
mod recorder;
mod release;
mod set;
mod setup;
mod taught;
mod teach_file;
mod teacher;

use skills::Demonstration;

use crate::error::Error;
use crate::object::ObjectId;
use crate::reference_point::ReferencePoint;
use crate::scene::Scene;
use crate::world::World;
pub use demo_skill::{DEMO_SKILLS, DemoSkill, Direction, Vessel};
use expected_effect::ExpectedEffect;
use recorder::Recorder;
pub use recorder::{round_position, round_time};
pub use teach_file::{
    Amount, Expect, GripperName, GripperSpec, HoldSpec, Person, PointFrame, Put, RestsOn,
    SetupStep, StartName, StartSpec, Switch, TaughtMove, TeachFile, Teaching, Variant,
    teach_schema,
};
use teacher::{Move, Teacher, perform};

/// The most demonstrations one call of [`demonstrate`] records (a skill learns from a few; the
/// shipped ones have 4 to 12).
pub const MAX_DEMONSTRATIONS: usize = 1000;

/// The object name under which every sample records the skill's reference object, beside the
/// scene's objects: the skills' convention, [`skills::config_from_demos::REFERENCE_OBJECT`].
pub const TARGET: &str = skills::config_from_demos::REFERENCE_OBJECT;

/// The object name under which the samples of a taught skill whose setup holds an object record
/// that object: the skills' tool-point convention, [`skills::tool_point::TOOL_OBJECT`].
pub const HELD: &str = skills::tool_point::TOOL_OBJECT;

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
    /// The point of the reference recorded as [`TARGET`].
    pub reference_point: ReferencePoint,
    /// The object recorded as [`HELD`], if any.
    pub held: Option<ObjectId>,
    /// The teacher's motion, one step per sample after the first: what another world (the
    /// physics engine) performs to be taught the same demonstration.
    pub motion: Vec<TeacherStep>,
}

/// One control period of the teacher's motion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TeacherStep {
    /// Where the teacher moved the end-effector to (the minimum-jerk point, tremor included),
    /// base frame, metres.
    pub desired: nalgebra::Vector3<f64>,
    /// What the teacher commanded the gripper (0 closed … 100 open): a teaching interface
    /// records the command, as a physical gripper closed on a food stops at its width.
    pub openness: f64,
}

/// Records `count` demonstrations of `skill` in `scene`; demonstration `i` is drawn from
/// `seed` and `i` only, so the same arguments give the same bytes. Each is checked to have
/// produced its effect in the world.
///
/// # Errors
/// `count` outside 1..=[`MAX_DEMONSTRATIONS`] ([`Error::OutOfRange`]), a scene that lacks what
/// the skill needs ([`Error::Demonstrator`]), a demonstration without its effect
/// ([`Error::DemonstrationFailed`]).
pub fn demonstrate(
    scene: &Scene,
    skill: DemoSkill,
    count: usize,
    seed: u64,
) -> Result<Vec<Recording>, Error> {
    demonstrate_from(scene, skill, 0, count, seed)
}

/// As [`demonstrate`], numbering the demonstrations from `first`: demonstration `first + k` is
/// what it would be in a longer call from 0 with the same seed (each index has its own random
/// stream), so more demonstrations can be added to a folder, in another scene too, without
/// renaming the ones there.
///
/// # Errors
/// As [`demonstrate`]; `first + count` may be at most [`MAX_DEMONSTRATIONS`] too.
pub fn demonstrate_from(
    scene: &Scene,
    skill: DemoSkill,
    first: usize,
    count: usize,
    seed: u64,
) -> Result<Vec<Recording>, Error> {
    demonstrate_from_until(scene, skill, first, count, seed, skills::stop::Stop::NEVER)
}

/// [`demonstrate_from`] that ends with [`skills::Error::Stopped`] (inside [`Error::Skills`])
/// once `stop` is requested, checked before each demonstration.
///
/// # Errors
/// As [`demonstrate_from`], and the stop.
pub fn demonstrate_from_until(
    scene: &Scene,
    skill: DemoSkill,
    first: usize,
    count: usize,
    seed: u64,
    stop: skills::stop::Stop,
) -> Result<Vec<Recording>, Error> {
    check_count(first, count)?;
    (first..first + count)
        .map(|index| {
            stopped(stop)?;
            demonstrate_one(scene, skill, index, seed)
        })
        .collect()
}

/// The error of a requested stop.
fn stopped(stop: skills::stop::Stop) -> Result<(), Error> {
    if stop.requested() { Err(Error::Skills(skills::Error::Stopped)) } else { Ok(()) }
}

/// `count` demonstrations numbered from `first` are within [`MAX_DEMONSTRATIONS`].
fn check_count(first: usize, count: usize) -> Result<(), Error> {
    if !(1..=MAX_DEMONSTRATIONS).contains(&count) {
        return Err(Error::OutOfRange {
            parameter: "count",
            value: count.to_string(),
            expected: format!("1..={MAX_DEMONSTRATIONS} demonstrations"),
        });
    }
    if first.saturating_add(count) > MAX_DEMONSTRATIONS {
        return Err(Error::OutOfRange {
            parameter: "first index",
            value: first.to_string(),
            expected: format!("first index + count at most {MAX_DEMONSTRATIONS}"),
        });
    }
    Ok(())
}

/// The file name demonstration `index` of `skill` is written to: `<skill>-<index>.mcap`.
pub fn demo_file_name(skill: &str, index: usize) -> String {
    format!("{skill}-{index}.mcap")
}

/// A demonstration's own random stream: a SplitMix64 step over (seed, index) so that streams of
/// neighbouring seeds or indices are unrelated.
fn demo_seed(seed: u64, index: usize) -> u64 {
    let mut z = seed ^ (index as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// What a skill script hands back for one demonstration, its setup done in the world: the
/// reference object, the moves to perform and record, what they must achieve, the effect label.
#[derive(Debug)]
struct Script {
    reference: ObjectId,
    /// The point of the reference recorded as [`TARGET`].
    reference_point: ReferencePoint,
    /// The object in the hand when the recording starts, recorded as [`HELD`] (taught skills
    /// whose setup holds one; the built-in scripts record none, so their files stay as shipped).
    held: Option<ObjectId>,
    moves: Vec<Move>,
    expected: ExpectedEffect,
    effect: String,
}

/// What every skill script knows of the demonstration it prepares.
#[derive(Debug, Clone, Copy)]
struct DemoContext<'a> {
    scene: &'a Scene,
    skill: DemoSkill,
    index: usize,
}

impl DemoContext<'_> {
    /// The error of a demonstration that did not go as scripted.
    fn failed(&self, reason: String) -> Error {
        Error::DemonstrationFailed { skill: self.skill.name(), index: self.index, reason }
    }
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
    let context = DemoContext { scene, skill, index };
    let (w, t) = (&mut world, &mut teacher);
    let script = match skill {
        DemoSkill::Grasp(vessel) => grasp::script(&context, vessel, w, t)?,
        DemoSkill::Release(vessel) => release::script(&context, vessel, w, t)?,
        DemoSkill::Push(direction) => push::script(&context, direction, w, t)?,
        DemoSkill::Set(direction) => set::script(&context, direction, w, t)?,
    };

    record(world, teacher, script, &skill.name(), index)
}

/// Records demonstrations `first..first + count` of a taught skill ([`Teaching`], read from its
/// teaching file): as [`demonstrate_from`], each from `seed` and its index only.
///
/// # Errors
/// `count` or `first` out of range ([`Error::OutOfRange`]), a demonstration without its
/// expected effect ([`Error::DemonstrationFailed`]).
pub fn demonstrate_taught(
    scene: &Scene,
    teaching: &Teaching,
    first: usize,
    count: usize,
    seed: u64,
) -> Result<Vec<Recording>, Error> {
    demonstrate_taught_until(scene, teaching, first, count, seed, skills::stop::Stop::NEVER)
}

/// [`demonstrate_taught`] that ends with [`skills::Error::Stopped`] (inside [`Error::Skills`])
/// once `stop` is requested, checked before each demonstration.
///
/// # Errors
/// As [`demonstrate_taught`], and the stop.
pub fn demonstrate_taught_until(
    scene: &Scene,
    teaching: &Teaching,
    first: usize,
    count: usize,
    seed: u64,
    stop: skills::stop::Stop,
) -> Result<Vec<Recording>, Error> {
    check_count(first, count)?;
    (first..first + count)
        .map(|index| {
            stopped(stop)?;
            let stream = demo_seed(seed, index);
            let mut teacher = Teacher::with_person(stream, teaching.person);
            let mut world = World::new(scene, stream ^ 0x5EED);
            let script = taught::script(scene, teaching, index, &mut world, &mut teacher)?;
            record(world, teacher, script, teaching.skill(), index)
        })
        .collect()
}

/// Performs `script` from `world` as it is after the setup, recording every step, and checks
/// its effect.
fn record(
    mut world: World,
    mut teacher: Teacher,
    script: Script,
    skill: &str,
    index: usize,
) -> Result<Recording, Error> {
    let Script { reference, reference_point, held, moves, expected, effect } = script;
    let initial = world.clone();
    let mut recorder = Recorder::new(&world, reference, reference_point, held);
    recorder.sample(&mut world);
    perform(&mut world, &mut teacher, &moves, Some(&mut recorder));
    expected.verify(&world).map_err(|reason| Error::DemonstrationFailed {
        skill: skill.to_owned(),
        index,
        reason,
    })?;
    let motion = std::mem::take(&mut recorder.motion);
    let demonstration = Demonstration::new(effect, recorder.samples, format!("{skill}-{index}"))?;
    Ok(Recording { demonstration, initial, last: world, reference, reference_point, held, motion })
}
