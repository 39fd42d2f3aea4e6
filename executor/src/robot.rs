//! The world interface: what the perception-action loop needs from a robot, and nothing more.
//! The loop observes into a [`Snapshot`], commands the end-effector and the gripper, advances one
//! control period and reads the clock, through [`Robot`] only; it holds no simulator type. The
//! simulator is one implementation ([`SimulatedRobot`]), a ROS 2 arm another (its own crate, so
//! that DDS stays out of the core), a scripted test double a third.
//!
//! ```
//! use executor::{Executor, Robot, RunConfig};
//! use std::sync::atomic::AtomicBool;
//!
//! let kitchen = std::path::Path::new("../domains/kitchen/heat_croissant.pddl");
//! let executor = Executor::load(kitchen, None)?;
//! let config = RunConfig { seed: 1, ..RunConfig::default() };
//! // Any `Robot` goes here; the simulator's adapter applies the config's perturbations.
//! let mut robot = executor.simulated_robot(&config)?;
//! let report = executor.run_on(&mut robot, &config, &mut (), &AtomicBool::new(false))?;
//! assert!(report.goal_reached, "{}", report.end_reason);
//! // Every run ends with the arm told to stand still.
//! assert_eq!(robot.last_displacement(), nalgebra::Vector3::zeros());
//! # Ok::<(), executor::Error>(())
//! ```

mod simulated;

use nalgebra::Vector3;

use crate::report::{KnockReport, PerturbationReport};
use crate::snapshot::Snapshot;

pub(crate) use simulated::limits_of;
pub use simulated::{SimulatedRobot, object_view};

/// What the arm's own sensors (joint encoders, the gripper's) say, as opposed to what motion
/// capture observes: exact where observations are noisy, so the loop drives start poses by it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmState {
    /// `world_from_gripper` translation, metres, robot base frame.
    pub position: Vector3<f64>,
    /// Gripper openness, 0 closed to 100 open.
    pub openness: f64,
    /// The arm's controller reports that it is held still (it will not follow commands now).
    pub held: bool,
}

/// The arm's limits the loop honours: commands are clipped to `speed_limit`, the rim guard keeps
/// a gripper of `radius` clear, random start poses are drawn within `start_min..=start_max`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ArmLimits {
    /// Top end-effector speed, metres per second.
    pub speed_limit: f64,
    /// The gripper's radius, metres.
    pub radius: f64,
    /// The corner of the random start region nearest the origin.
    pub start_min: Vector3<f64>,
    /// The opposite corner.
    pub start_max: Vector3<f64>,
    /// The arm's shoulder: the end-effector stays within `reach` of it.
    pub shoulder: Vector3<f64>,
    /// The arm's reach from the shoulder, metres.
    pub reach: f64,
    /// How far from the end-effector the closing gripper takes hold, metres.
    pub grasp_tolerance: f64,
}

/// Why a robot could not observe or obey. The simulator never fails; a robot over a network does.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RobotError {
    /// A source of observations went silent (its publisher vanished, the link dropped).
    #[error("{source_name} stopped answering {after:.3} s into the run")]
    Lost {
        /// The source (a topic, an object's pose).
        source_name: String,
        /// The robot's clock when it was missed, seconds.
        after: f64,
    },
    /// An observation is older than the robot accepts: the arm is stopped rather than driven blind.
    #[error("{source_name} is {age:.3} s old (at most {max_age} s accepted)")]
    Stale {
        /// The source.
        source_name: String,
        /// Its age, seconds.
        age: f64,
        /// The configured bound, seconds.
        max_age: f64,
    },
    /// An observation that cannot be true (a NaN pose, a frame other than the base frame).
    #[error("{source_name}: {why}")]
    Invalid {
        /// The source.
        source_name: String,
        /// What is wrong with it.
        why: String,
    },
    /// Sources that sent nothing from the start: a topic nobody publishes, a wrong name or
    /// domain, a QoS mismatch.
    #[error("never heard from {sources} within {within} s")]
    NeverHeard {
        /// The sources, comma-separated.
        sources: String,
        /// How long the robot waited, seconds.
        within: f64,
    },
    /// A stop request (SIGINT, SIGTERM) ended a wait for the robot before the run began.
    #[error("interrupted while waiting for {waiting_for}")]
    Interrupted {
        /// What was being waited for.
        waiting_for: String,
    },
    /// The transport under the robot failed.
    #[error("the robot's transport failed")]
    Transport(#[source] Box<dyn std::error::Error + Send + Sync>),
}

/// A world the perception-action loop can drive: a simulator, a real arm, a test double.
///
/// One control cycle is: [`Robot::observe`], then [`Robot::move_end_effector`] and
/// [`Robot::drive_gripper`], then [`Robot::advance`]. Commands hold until replaced, as a
/// velocity command does on a real arm; the loop sends both before every advance and ends every
/// run, whatever ended it, with [`Robot::stop`].
pub trait Robot {
    /// The robot's clock: seconds since it was opened (from message stamps on a real robot).
    fn time(&self) -> f64;

    /// The control period, seconds: how long [`Robot::advance`] lets the commands act.
    fn period(&self) -> f64;

    /// Observes the world into `snapshot`: the end-effector, the gripper and every object's
    /// pose and attributes, adding the objects it sees for the first time. Reusing one snapshot
    /// keeps the steady state free of allocation.
    fn observe(&mut self, snapshot: &mut Snapshot) -> Result<(), RobotError>;

    /// The arm's own state, as of the last period.
    fn arm(&self) -> ArmState;

    /// Commands the end-effector to move by `displacement` (metres, base frame) over the next
    /// control period: a twist of `displacement / period()`. The loop has already clipped it to
    /// the speed limit and replaced non-finite values by zero.
    fn move_end_effector(&mut self, displacement: Vector3<f64>) -> Result<(), RobotError>;

    /// Commands the gripper towards `openness` (0 closed … 100 open).
    fn drive_gripper(&mut self, openness: f64) -> Result<(), RobotError>;

    /// Lets one control period pass under the last commands; perturbations the world applied
    /// meanwhile, if the robot knows of any (the simulator's schedules do), go to `perturbed`.
    fn advance(&mut self, perturbed: &mut Vec<PerturbationReport>) -> Result<(), RobotError>;

    /// Moves into `out` the objects the arm knocked off their support since the last call, if
    /// the robot can tell (the simulator can; a real robot reports none).
    fn take_knocks(&mut self, out: &mut Vec<KnockReport>) {
        let _ = out;
    }

    /// Names the action that is running (`grasp`), `None` between actions. The simulator's
    /// schedules trigger on it; a real robot has no use for it.
    fn set_phase(&mut self, label: Option<&str>) {
        let _ = label;
    }

    /// Stops the arm: a zero twist, the gripper left as it is (opening it could drop what it
    /// holds).
    fn stop(&mut self) -> Result<(), RobotError> {
        self.move_end_effector(Vector3::zeros())
    }
}

/// `displacement` as the loop sends it: non-finite values become no movement, and its length
/// is at most `max` (the speed limit times the period).
pub(crate) fn clip_displacement(displacement: Vector3<f64>, max: f64) -> Vector3<f64> {
    if !displacement.iter().all(|v| v.is_finite()) {
        return Vector3::zeros();
    }
    let norm = displacement.norm();
    if norm > max { displacement * (max / norm) } else { displacement }
}

#[cfg(test)]
mod scripted;
