//! A scripted robot: the test double of the world interface. It replays observations (the last
//! one for ever), records every call the loop makes, and fails when told to, so that tests
//! check the loop's behaviour through [`Robot`] alone: what it commands and when it stops.

use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};

use nalgebra::Vector3;

use super::{ArmState, Robot, RobotError, SimulatedRobot};
use crate::error::Error;
use crate::executor::Executor;
use crate::observer::{MovementRecord, RunObserver};
use crate::report::PerturbationReport;
use crate::run::RunConfig;
use crate::snapshot::Snapshot;

/// One call the loop made.
#[derive(Debug, Clone, PartialEq)]
enum Call {
    Observe,
    Move(Vector3<f64>),
    Grip(f64),
    Advance,
}

#[derive(Debug)]
struct ScriptedRobot {
    script: Vec<Snapshot>,
    period: f64,
    periods: usize,
    /// `observe` fails with [`RobotError::Lost`] from this call on.
    fail_at_observe: Option<usize>,
    observed: usize,
    calls: Vec<Call>,
}

impl ScriptedRobot {
    fn new(script: Vec<Snapshot>, period: f64) -> Self {
        Self { script, period, periods: 0, fail_at_observe: None, observed: 0, calls: Vec::new() }
    }

    fn moves(&self) -> impl Iterator<Item = Vector3<f64>> + '_ {
        self.calls.iter().filter_map(|c| match c {
            Call::Move(d) => Some(*d),
            _ => None,
        })
    }
}

impl Robot for ScriptedRobot {
    fn time(&self) -> f64 {
        self.periods as f64 * self.period
    }

    fn period(&self) -> f64 {
        self.period
    }

    fn observe(&mut self, snapshot: &mut Snapshot) -> Result<(), RobotError> {
        self.calls.push(Call::Observe);
        self.observed += 1;
        if self.fail_at_observe.is_some_and(|n| self.observed >= n) {
            return Err(RobotError::Lost {
                source_name: "/croissant/pose".into(),
                after: self.time(),
            });
        }
        let index = self.periods.min(self.script.len() - 1);
        snapshot.clone_from(&self.script[index]);
        snapshot.time = self.time();
        Ok(())
    }

    fn arm(&self) -> ArmState {
        let last = &self.script[self.periods.min(self.script.len() - 1)];
        ArmState { position: last.end_effector, openness: last.openness, held: false }
    }

    fn move_end_effector(&mut self, displacement: Vector3<f64>) -> Result<(), RobotError> {
        self.calls.push(Call::Move(displacement));
        Ok(())
    }

    fn drive_gripper(&mut self, openness: f64) -> Result<(), RobotError> {
        self.calls.push(Call::Grip(openness));
        Ok(())
    }

    fn advance(&mut self, _: &mut Vec<PerturbationReport>) -> Result<(), RobotError> {
        self.calls.push(Call::Advance);
        self.periods += 1;
        Ok(())
    }
}

fn kitchen() -> Executor {
    Executor::load(Path::new("../domains/kitchen/heat_croissant.pddl"), None)
        .unwrap_or_else(|e| panic!("the kitchen loads: {e}"))
}

/// The kitchen's first observation, replayed: an arm that never moves, whatever it is told.
fn frozen_kitchen(executor: &Executor, period: f64) -> ScriptedRobot {
    let mut sim = SimulatedRobot::new(executor.scene(), 0, None);
    let mut first = Snapshot::empty();
    sim.observe(&mut first).unwrap_or_else(|e| panic!("the simulator observes: {e}"));
    ScriptedRobot::new(vec![first], period)
}

const QUICK: RunConfig = RunConfig {
    seed: 0,
    perturbations: crate::run::PerturbationSource::None,
    max_replans: 1,
    random_starts: true,
    forced_plan: None,
    max_time: 30.0,
    execution: crate::run::Execution::PerCycle,
    fallback: skills::fallback::Fallback::Default,
    repellers: true,
};

#[test]
fn a_run_that_stalls_clips_every_command_to_the_speed_limit_and_ends_with_a_zero_twist() {
    let executor = kitchen();
    // A period ten times shorter than the scene's: the skills' steps exceed the limit per period.
    let period = executor.scene().time_step() / 10.0;
    let mut robot = frozen_kitchen(&executor, period);
    let report = executor
        .run_on(&mut robot, &QUICK, &mut (), &AtomicBool::new(false))
        .unwrap_or_else(|e| panic!("the run ends by itself: {e}"));
    assert!(!report.goal_reached);
    assert!(
        report.actions.iter().any(|a| a.outcome == crate::report::ActionOutcome::Stalled),
        "{report:?}"
    );
    let max = executor.scene().robot().speed_limit * period;
    let longest = robot.moves().map(|d| d.norm()).fold(0.0, f64::max);
    assert!(longest <= max * (1.0 + 1e-12), "{longest} m per period, limit {max} m");
    assert!(longest >= max * (1.0 - 1e-9), "no command reached the limit: {longest} m, {max} m");
    assert_eq!(robot.calls.last(), Some(&Call::Move(Vector3::zeros())), "stopped last");
}

#[test]
fn a_robot_error_ends_the_run_with_that_error_and_a_zero_twist() {
    let executor = kitchen();
    let mut robot = frozen_kitchen(&executor, executor.scene().time_step());
    robot.fail_at_observe = Some(20);
    let error = executor
        .run_on(&mut robot, &QUICK, &mut (), &AtomicBool::new(false))
        .expect_err("the lost observation ends the run");
    assert!(matches!(error, Error::Robot(RobotError::Lost { .. })), "{error:?}");
    assert_eq!(robot.calls.last(), Some(&Call::Move(Vector3::zeros())));
    // Nothing was commanded after the failed observation but the stop.
    let failed = robot.calls.iter().filter(|c| **c == Call::Observe).count();
    assert_eq!(failed, 20, "the loop observes no more once the robot failed");
    let after = robot.calls.iter().rposition(|c| *c == Call::Observe).map_or(0, |i| i + 1);
    assert_eq!(&robot.calls[after..], &[Call::Move(Vector3::zeros())]);
}

/// Asks the run to stop once it has stepped `after` periods, as a SIGINT handler would.
struct StopAfter<'a> {
    after: usize,
    stop: &'a AtomicBool,
}

impl RunObserver for StopAfter<'_> {
    fn step(&mut self, _: &Snapshot, _: usize, _: Option<&MovementRecord>) {
        self.after = self.after.saturating_sub(1);
        if self.after == 0 {
            self.stop.store(true, Ordering::Relaxed);
        }
    }
}

#[test]
fn a_stop_request_ends_the_run_at_the_next_cycle_with_a_zero_twist_and_the_gripper_unchanged() {
    let executor = kitchen();
    let mut robot = frozen_kitchen(&executor, executor.scene().time_step());
    let stop = AtomicBool::new(false);
    let config = RunConfig { random_starts: false, ..QUICK };
    let report = executor
        .run_on(&mut robot, &config, &mut StopAfter { after: 5, stop: &stop }, &stop)
        .unwrap_or_else(|e| panic!("a stopped run reports: {e}"));
    assert!(report.end_reason.contains("stopped"), "{}", report.end_reason);
    assert_eq!(report.steps, 5);
    let advances = robot.calls.iter().filter(|c| **c == Call::Advance).count();
    assert_eq!(advances, 5, "no period after the stop request");
    // The last period's commands, then the stop: a zero twist and no gripper command.
    let tail = &robot.calls[robot.calls.iter().rposition(|c| *c == Call::Advance).unwrap_or(0)..];
    assert!(!tail.iter().any(|c| matches!(c, Call::Grip(_))), "{tail:?}");
    assert_eq!(tail.last(), Some(&Call::Move(Vector3::zeros())));
}

/// The simulator with a physical gripper's reading: closed on a food, the fingers stop at its
/// width, so the openness reads [`StoppedFingers::WIDTH`] however hard they are told to close.
struct StoppedFingers {
    sim: SimulatedRobot,
    holding: bool,
    grips: Vec<f64>,
}

impl StoppedFingers {
    /// Below the open threshold (50), as a real grip on a 5 cm food with 11 cm of travel reads.
    const WIDTH: f64 = 40.0;

    fn reading(&self, openness: f64) -> f64 {
        if self.holding { openness.max(Self::WIDTH) } else { openness }
    }
}

impl Robot for StoppedFingers {
    fn time(&self) -> f64 {
        self.sim.time()
    }

    fn period(&self) -> f64 {
        self.sim.period()
    }

    fn observe(&mut self, snapshot: &mut Snapshot) -> Result<(), RobotError> {
        self.sim.observe(snapshot)?;
        self.holding = snapshot.held.is_some();
        snapshot.openness = self.reading(snapshot.openness);
        Ok(())
    }

    fn arm(&self) -> ArmState {
        let arm = self.sim.arm();
        ArmState { openness: self.reading(arm.openness), ..arm }
    }

    fn move_end_effector(&mut self, displacement: Vector3<f64>) -> Result<(), RobotError> {
        self.sim.move_end_effector(displacement)
    }

    fn drive_gripper(&mut self, openness: f64) -> Result<(), RobotError> {
        self.grips.push(openness);
        self.sim.drive_gripper(openness)
    }

    fn advance(&mut self, perturbed: &mut Vec<PerturbationReport>) -> Result<(), RobotError> {
        self.sim.advance(perturbed)
    }
}

#[test]
fn moves_between_actions_keep_commanding_a_closed_gripper_closed_not_the_width_it_reads() {
    let executor = kitchen();
    let sim = SimulatedRobot::new(executor.scene(), 3, None);
    let mut robot = StoppedFingers { sim, holding: false, grips: Vec::new() };
    let config = RunConfig { max_time: 12.0, ..QUICK };
    let report = executor
        .run_on(&mut robot, &config, &mut (), &AtomicBool::new(false))
        .unwrap_or_else(|e| panic!("the run ends by itself: {e}"));
    // The grasp ends once the food is held; the release then lifts it first (`start: {lift}`).
    let grasp = report.actions.iter().position(|a| a.name.starts_with("(grasp"));
    assert!(
        grasp.is_some_and(|i| report.actions[i].outcome == crate::report::ActionOutcome::Done
            && report.actions.get(i + 1).is_some_and(|a| a.name.starts_with("(release"))),
        "{:?}",
        report.actions
    );
    // Commanding the width it reads would stop the fingers squeezing: the food would slip.
    let width = robot.grips.iter().filter(|&&g| (g - StoppedFingers::WIDTH).abs() < 0.5).count();
    assert_eq!(width, 0, "{} gripper commands at the width the fingers read", width);
}
