//! Teaching in physics: the scripted teacher's demonstration performed by the MuJoCo hand and
//! recorded from what MuJoCo observes, so that a skill learns the relations, openness and
//! states a gripper that holds by friction produces.
//!
//! The teacher's script (its approach points, its person, its tremor) is computed in the
//! kinematic world as `planner demo` always does ([`sim::demonstrator`]); what changes is who
//! moves. The physics world is set up as the kinematic one is after the (unrecorded) setup
//! ([`MujocoRobot::arrange_like`]), then at each period the hand is driven towards the
//! teacher's point for that period (the twist that closes the gap, as a person guiding the arm
//! does) and the gripper gets the teacher's command. Each sample records MuJoCo's observation:
//! the end-effector and every object with the scene's sensing noise, `grasped` from the
//! gripper's own signals, the food's temperature, the stove's state. The openness recorded is
//! the one the kinematic demonstration recorded at that step: the teacher's command as a
//! gripper with nothing between its fingers follows it (closing over a fifth of a second), not
//! the physical fingers stopped at the food's width (a skill that replayed that width would
//! stop squeezing, and one that learned the bare command would close before it arrives).
//!
//! A demonstration counts only if it did in physics what it did in the kinematic world
//! ([`Mismatch`]): the same object in the hand at the end (a grasp whose food slipped is
//! discarded), every other free body within [`PLACE_TOLERANCE`] of where the kinematic world left it
//! (a release that dropped the food on the rim, a push that rotated the block away), the same
//! stoves lit (a press that did not press).

use std::collections::BTreeMap;

use executor::{Robot, snapshot::Snapshot};
use sim::{
    Scene,
    demonstrator::{HELD, Recording, TARGET, round_position, round_time},
    object::Kind,
};
use skills::{Demonstration, demonstration::Sample};

use crate::{Motion, MujocoError, MujocoRobot};

/// How far, metres, a free body may end from where the kinematic world left it and the
/// demonstration still count: a food released 4 cm off where the kinematic rule dropped it
/// is still in the container; one on the rim or the table is not.
pub const PLACE_TOLERANCE: f64 = 0.04;

/// How a demonstration performed in physics ended differently from the kinematic one.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Mismatch {
    /// The hand held something else (or nothing) at the end.
    #[error(
        "the hand held {physics} at the end, where the kinematic demonstration held {kinematic}"
    )]
    Held {
        /// What MuJoCo's gripper held (`nothing` or a name).
        physics: String,
        /// What the kinematic gripper held.
        kinematic: String,
    },
    /// A free body ended elsewhere.
    #[error("{object} ended {distance:.3} m from where the kinematic demonstration left it")]
    Placed {
        /// The object's name.
        object: String,
        /// How far from the kinematic world's position, metres.
        distance: f64,
    },
    /// A stove ended in the other state.
    #[error("{stove} ended {}, unlike the kinematic demonstration", if *lit { "lit" } else { "off" })]
    Stove {
        /// The stove's name.
        stove: String,
        /// Whether it ended lit in physics.
        lit: bool,
    },
}

/// What can end a demonstration in physics.
#[derive(Debug, thiserror::Error)]
pub enum TeachError {
    /// The scene's model was refused.
    #[error(transparent)]
    Model(#[from] MujocoError),
    /// The physics world reported a fault (it diverged).
    #[error("the physics world failed: {0}")]
    Robot(#[from] executor::robot::RobotError),
    /// The recorded demonstration is not a valid one (no samples).
    #[error(transparent)]
    Skills(#[from] skills::Error),
    /// The demonstration did not do in physics what it did in the kinematic world.
    #[error("{0}")]
    Mismatch(#[from] Mismatch),
}

/// Performs `recording` (made by the kinematic teacher in `scene`) in MuJoCo and returns the
/// demonstration MuJoCo recorded, with the kinematic one's effect label and origin; `seed`
/// drives MuJoCo's sensing noise.
///
/// # Errors
/// A model MuJoCo refuses, a diverged simulation, or a [`Mismatch`] with the kinematic
/// demonstration's outcome.
pub fn perform_in_physics(
    scene: &Scene,
    recording: &Recording,
    seed: u64,
) -> Result<Demonstration, TeachError> {
    let mut robot = MujocoRobot::new(scene, seed, None)?;
    robot.arrange_like(&recording.initial);
    let objects = recording.initial.objects();
    let names: Vec<&str> = objects.iter().map(|o| o.name()).collect();
    let reference = recording.reference.index();
    let target_offset =
        recording.reference_point.offset(objects[reference].shape()).unwrap_or_default();
    let food = objects.iter().position(|o| o.kind() == Kind::Food);
    let stove = objects
        .iter()
        .find(|o| o.kind() == Kind::Button && !o.controls().is_empty())
        .map(|b| b.controls()[0].index());
    let walls: Vec<bool> = objects.iter().map(|o| o.kind() == Kind::Wall).collect();
    let start = robot.time();
    let mut snapshot = Snapshot::empty();
    let mut sample = |robot: &mut MujocoRobot, openness: f64| -> Result<Sample, TeachError> {
        robot.observe(&mut snapshot)?;
        let mut objects = BTreeMap::new();
        let position = |name: &str| snapshot.objects.get(name).map(|v| round_position(v.position));
        for (name, wall) in names.iter().zip(&walls) {
            if let (false, Some(p)) = (*wall, position(name)) {
                objects.insert((*name).to_owned(), p);
            }
        }
        if let Some(p) = position(names[reference]) {
            objects.insert(TARGET.to_owned(), round_position(p + target_offset));
        }
        if let Some(p) = recording.held.and_then(|h| position(names[h.index()])) {
            objects.insert(HELD.to_owned(), p);
        }
        let mut states = BTreeMap::new();
        if let Some(food) = food {
            states.insert("grasped".to_owned(), snapshot.held.is_some().to_string());
            let t = robot.temperature(food).unwrap_or(sim::object::Temperature::Cold);
            states.insert("temperature".to_owned(), t.as_str().to_owned());
        }
        if let Some(stove) = stove {
            let lit = if robot.is_lit(stove) { "on" } else { "off" };
            states.insert("stove".to_owned(), lit.to_owned());
        }
        Ok(Sample {
            t: round_time(robot.time() - start),
            end_effector: round_position(snapshot.end_effector),
            openness: (openness * 1e3).round() / 1e3,
            objects,
            states,
        })
    };
    let kinematic = &recording.demonstration.samples;
    let mut samples = Vec::with_capacity(kinematic.len());
    samples.push(sample(&mut robot, kinematic.first().map_or(100.0, |s| s.openness))?);
    let mut none = Vec::new();
    for (step, as_taught) in recording.motion.iter().zip(kinematic.iter().skip(1)) {
        robot.move_end_effector(step.desired - robot.hand_position())?;
        robot.drive_gripper(step.openness)?;
        robot.advance(&mut none)?;
        samples.push(sample(&mut robot, as_taught.openness)?);
    }
    check_outcome(&robot, &recording.last)?;
    let d = &recording.demonstration;
    Ok(Demonstration::new(d.effect.clone(), samples, d.origin.clone())?)
}

/// Whether the physics world ended as the kinematic one did (see [`Mismatch`]).
fn check_outcome(robot: &MujocoRobot, last: &sim::World) -> Result<(), Mismatch> {
    let name =
        |i: Option<usize>| i.map_or("nothing".to_owned(), |i| last.objects()[i].name().into());
    let kinematic = last.end_effector().attached().map(|id| id.index());
    if robot.holding() != kinematic {
        return Err(Mismatch::Held { physics: name(robot.holding()), kinematic: name(kinematic) });
    }
    for (i, o) in last.objects().iter().enumerate() {
        // Where a held object hangs is the grip's (a pan held by its handle tilts): that both
        // hands hold it is the check.
        if robot.motion(i) == Motion::Free && kinematic != Some(i) {
            let distance = (robot.position(i) - o.position()).norm();
            if distance > PLACE_TOLERANCE {
                return Err(Mismatch::Placed { object: o.name().to_owned(), distance });
            }
        }
        if o.kind() == Kind::Stove && robot.is_lit(i) != o.is_lit() {
            return Err(Mismatch::Stove { stove: o.name().to_owned(), lit: robot.is_lit(i) });
        }
    }
    Ok(())
}
