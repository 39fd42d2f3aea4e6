//! A skill evaluated in the world it runs in (`planner skill eval-step PROBLEM STEP`): one plan
//! step, started again and again from perturbed end-effector poses in the problem's simulated
//! scene, each attempt executed by the run's own action loop (`Executor::run_one_action`: its
//! start pose, per-cycle inference under the rim guard and repellers, patience, time-out and
//! gripper completion) and judged by the step's effects as perception observes them.
//!
//! `skills::evaluation::evaluate` rolls a skill out over a free-space point model, where a pushed object
//! moves only while the hand stays within a switch tolerance of the demonstrated contact; the
//! world pushes whatever the gripper's body touches. This evaluation measures the skill with the
//! world's contacts, from the starts a plan can run it from: a drawn start counts only when the
//! step's preconditions hold there (a push starts where its `ee-at-*` precondition lets it; a
//! start the precondition rules out is drawn again), so the figure is the success rate of the
//! action as a run executes it.

use std::collections::BTreeMap;
use std::sync::atomic::AtomicBool;

use nalgebra::Vector3;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use crate::binding::{BindingKind, StartPose};
use crate::error::{Error, Result};
use crate::executor::Executor;
use crate::monitor::{MonitorError, Step};
use crate::report::ActionOutcome;
use crate::robot::{Robot, SimulatedRobot};
use crate::run::RunConfig;
use crate::snapshot::Snapshot;

/// Parameters of an in-world evaluation.
#[derive(Debug, Clone, PartialEq)]
pub struct StepEvalConfig {
    /// Attempts to evaluate (starts where the preconditions hold).
    pub starts: usize,
    /// Seeds the start draws and each attempt's sensor noise.
    pub seed: u64,
    /// Each start is the reference point plus a demonstrated start relation, displaced
    /// uniformly within ±spread on each axis, metres.
    pub spread: f64,
    /// Draws per accepted start before the evaluation gives up on the preconditions.
    pub max_draws: usize,
    /// Plan steps run first in each attempt's world (`(grasp croissant dish)` before a
    /// release): the step is evaluated from where they leave the world, the end-effector
    /// displaced within ±spread from there. A draw whose setup does not complete is drawn
    /// again. They run with the default execution, fallback and repellers whatever
    /// [`StepEvalConfig::run`] says, so that an ablation measures the evaluated step alone.
    pub after: Vec<String>,
    /// The run's settings for each attempt (execution, fallback, repellers, random starts).
    pub run: RunConfig,
    /// Read before each draw and every control cycle of an attempt: a stop ends the
    /// evaluation with [`skills::Error::Stopped`] (inside [`Error::Skill`]).
    pub stop: skills::stop::Stop,
}

/// The most attempts of one evaluation ([`StepEvalConfig::starts`]).
pub const MAX_STEP_EVAL_STARTS: usize = 10_000;

impl Default for StepEvalConfig {
    fn default() -> Self {
        Self {
            starts: 100,
            seed: 0,
            spread: 0.10,
            max_draws: 1000,
            after: Vec::new(),
            run: RunConfig::default(),
            stop: skills::stop::Stop::NEVER,
        }
    }
}

/// The outcome of an in-world evaluation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StepEvalReport {
    /// The plan step evaluated.
    pub step: String,
    /// The skill its binding names.
    pub skill: String,
    /// Attempts run.
    pub starts: usize,
    /// Attempts whose effects were observed.
    pub successes: usize,
    /// successes / starts.
    pub success_rate: f64,
    /// Attempts by outcome (`done`, `stalled`, `timed out`, `interrupted`).
    pub outcomes: BTreeMap<String, usize>,
    /// Starts drawn in all (accepted and ruled out by the preconditions or the table).
    pub draws: usize,
    /// Draws whose setup steps ([`StepEvalConfig::after`]) did not all complete.
    pub setup_failures: usize,
    /// Mean simulated seconds per attempt.
    pub mean_time: f64,
}

impl Executor {
    /// Evaluates plan step `step` (`(push-left cylinder c0_4 c0_3)`) in this problem's scene:
    /// `config.starts` attempts, each in a fresh world whose end-effector starts at the step's
    /// reference point plus one of its skill's demonstrated start relations (taken in turn),
    /// displaced within ±`config.spread`. A draw below the table top, beyond the arm's reach or
    /// where the step's preconditions do not hold is drawn again. A binding with `start:
    /// random` (and `config.run.random_starts`) starts from the scene's pose instead and
    /// drives to the run's random start pose, as a run does.
    ///
    /// # Errors
    /// The step names no bound skill or is not a plan step; a parameter is out of range;
    /// `config.max_draws` draws in a row found no start where the preconditions hold (the error
    /// names the missing facts of the last draw); the simulated robot failed.
    pub fn evaluate_step(&self, step: &str, config: &StepEvalConfig) -> Result<StepEvalReport> {
        self.evaluate_step_in(step, config, &mut |world, _| Ok(Box::new(world)))
    }

    /// [`Executor::evaluate_step`] whose attempts run in the world `attempt_world` makes of
    /// each accepted start: the simulator as drawn (and set up), and the attempt's seed. The
    /// draws, the preconditions and the setup steps stay the simulator's; a physics world
    /// arranges itself like it (`physics::MujocoRobot::arrange_like`) and runs the step.
    ///
    /// # Errors
    /// As [`Executor::evaluate_step`], and what `attempt_world` returns.
    pub fn evaluate_step_in(
        &self,
        step: &str,
        config: &StepEvalConfig,
        attempt_world: &mut dyn FnMut(SimulatedRobot, u64) -> Result<Box<dyn Robot>>,
    ) -> Result<StepEvalReport> {
        let parsed = Step::parse(step)
            .ok_or_else(|| Error::step(step, "not a plan step `(action arg …)`"))?;
        if !(1..=MAX_STEP_EVAL_STARTS).contains(&config.starts) {
            return Err(Error::step(
                &parsed,
                format!("--starts {} is not in 1..={MAX_STEP_EVAL_STARTS}", config.starts),
            ));
        }
        if !(0.0..=skills::evaluation::MAX_SPREAD).contains(&config.spread) {
            return Err(Error::step(
                &parsed,
                format!(
                    "--spread {} is not a length in [0, {}] m",
                    config.spread,
                    skills::evaluation::MAX_SPREAD
                ),
            ));
        }
        let after: Vec<Step> = config
            .after
            .iter()
            .map(|step| {
                Step::parse(step)
                    .ok_or_else(|| Error::step(step, "not a plan step `(action arg …)`"))
            })
            .collect::<Result<_>>()?;
        let binding = self
            .bindings
            .get(&parsed.name)
            .ok_or_else(|| Error::step(&parsed, "names no bound action"))?;
        let BindingKind::Skill { skill: skill_name, .. } = &binding.kind else {
            return Err(Error::step(&parsed, "is a `wait` action: no skill moves"));
        };
        let skill = self.skills.get(skill_name).ok_or_else(|| {
            Error::step(&parsed, format!("its skill `{skill_name}` is not loaded"))
        })?;
        let effect = binding
            .effect(&parsed.args)
            .ok_or_else(|| Error::step(&parsed, "is a `wait` action: no skill moves"))?;
        let starts: Vec<Vector3<f64>> = skill
            .demos()
            .iter()
            .filter(|d| d.effect == effect)
            .filter_map(|d| d.relation_path.first().copied())
            .collect();
        if starts.is_empty() {
            return Err(Error::step(
                &parsed,
                format!("its skill `{skill_name}` has no demonstration of `{effect}`"),
            ));
        }
        let mut snapshot = Snapshot::empty();
        SimulatedRobot::new(&self.scene, config.seed, None).observe(&mut snapshot)?;
        let reference = binding
            .reference_position(&parsed.args, &snapshot)
            .map_err(|why| Error::step(&parsed, why))?;
        let robot = self.scene.robot();
        let (table_top, shoulder) = (self.scene.table().top, Vector3::from(robot.shoulder));
        let random_start = matches!(binding.start, StartPose::Random) && config.run.random_starts;
        let mut rng = ChaCha8Rng::seed_from_u64(config.seed);
        let s = config.spread;
        let mut report = StepEvalReport {
            step: parsed.to_string(),
            skill: skill_name.clone(),
            starts: config.starts,
            successes: 0,
            success_rate: 0.0,
            outcomes: BTreeMap::new(),
            draws: 0,
            setup_failures: 0,
            mean_time: 0.0,
        };
        let mut total_time = 0.0;
        let never = AtomicBool::new(false);
        let flag = config.stop.flag().unwrap_or(&never);
        let stopped = || Error::Skill { skill: skill_name.clone(), source: skills::Error::Stopped };
        for k in 0..config.starts {
            let relation = starts[k % starts.len()];
            let (mut last_why, mut out_of_reach) = (None, 0);
            let mut accepted = None;
            for draw in 0..config.max_draws {
                if config.stop.requested() {
                    return Err(stopped());
                }
                report.draws += 1;
                let offset = skills::evaluation::start_offset(&mut rng, s);
                let seed = attempt_seed(config.seed, k, draw);
                let mut world = if after.is_empty() {
                    // A random start pose replaces the drawn one: the attempt starts from the
                    // scene's pose, and the run's loop drives to a random start as a run does.
                    let start = if random_start {
                        Vector3::from(robot.start)
                    } else {
                        reference + relation + offset
                    };
                    if start.z < table_top + robot.radius || (start - shoulder).norm() > robot.reach
                    {
                        out_of_reach += 1;
                        continue;
                    }
                    let scene = self.scene.clone().with_end_effector_start(start.into());
                    SimulatedRobot::new(&scene, seed, None)
                } else {
                    let mut world = SimulatedRobot::new(&self.scene, seed, None);
                    match self.run_setup(&mut world, &after, seed, &config.run, flag)? {
                        Setup::Done => {}
                        Setup::NotApplicable(why) => {
                            last_why = Some(why);
                            continue;
                        }
                        Setup::Failed => {
                            report.setup_failures += 1;
                            continue;
                        }
                    }
                    if !random_start {
                        world.displace_end_effector(offset);
                    }
                    world
                };
                world.observe(&mut snapshot)?;
                match self.monitor.check_step(&self.facts_of(&snapshot), &parsed) {
                    Ok(effects) => {
                        accepted = Some((world, effects, seed));
                        break;
                    }
                    // Only where the hand starts is drawn: what else fails fails everywhere
                    // (unless setup steps ran: their outcome varies with the seed).
                    Err(why @ MonitorError::NotApplicable { statics: false, .. }) => {
                        last_why = Some(why);
                    }
                    Err(why) => return Err(why.into()),
                }
            }
            let Some((world, effects, seed)) = accepted else {
                return Err(match last_why {
                    Some(source) => Error::NoStart {
                        step: parsed.to_string(),
                        draws: config.max_draws,
                        spread: s,
                        source,
                    },
                    None if out_of_reach > 0 => Error::step(
                        &parsed,
                        format!(
                            "every one of {out_of_reach} draws around the demonstrated start \
                             relation {:?} m lay below the table top or beyond the arm's reach",
                            relation.as_slice()
                        ),
                    ),
                    None => Error::step(
                        &parsed,
                        format!("its setup steps failed in each of {} draws", config.max_draws),
                    ),
                });
            };
            let run = RunConfig { seed, ..config.run.clone() };
            let mut world = attempt_world(world, seed)?;
            let attempt = self.run_one_action(world.as_mut(), &run, &parsed, &effects, flag)?;
            // An attempt the stop cut short is no outcome.
            if config.stop.requested() {
                return Err(stopped());
            }
            total_time += attempt.sim_time;
            if attempt.outcome == ActionOutcome::Done {
                report.successes += 1;
            }
            *report.outcomes.entry(attempt.outcome.to_string()).or_insert(0) += 1;
        }
        report.success_rate = report.successes as f64 / config.starts as f64;
        report.mean_time = total_time / config.starts as f64;
        Ok(report)
    }
}

/// How an attempt's setup steps went.
enum Setup {
    Done,
    /// A setup step's preconditions did not hold when it was due.
    NotApplicable(MonitorError),
    /// A setup step ran and did not complete.
    Failed,
}

impl Executor {
    /// The facts perception reads from `snapshot`.
    fn facts_of(&self, snapshot: &Snapshot) -> crate::facts::FactSet {
        let mut bits = crate::perception::FactBits::default();
        self.perception.evaluate(snapshot, &mut bits);
        self.perception.facts_of(&bits)
    }

    /// Runs `steps` in order on `world` with the run's action loop, in its default execution.
    fn run_setup(
        &self,
        world: &mut SimulatedRobot,
        steps: &[Step],
        seed: u64,
        run: &RunConfig,
        stop: &AtomicBool,
    ) -> Result<Setup> {
        let mut snapshot = Snapshot::empty();
        for (i, step) in steps.iter().enumerate() {
            world.observe(&mut snapshot)?;
            let effects = match self.monitor.check_step(&self.facts_of(&snapshot), step) {
                Ok(effects) => effects,
                Err(why @ MonitorError::NotApplicable { statics: false, .. }) => {
                    return Ok(Setup::NotApplicable(why));
                }
                Err(why) => return Err(why.into()),
            };
            let defaults = RunConfig::default();
            let config = RunConfig {
                seed: seed ^ (i as u64 + 1),
                execution: defaults.execution,
                fallback: defaults.fallback,
                repellers: defaults.repellers,
                ..run.clone()
            };
            if self.run_one_action(world, &config, step, &effects, stop)?.outcome
                != ActionOutcome::Done
            {
                return Ok(Setup::Failed);
            }
        }
        Ok(Setup::Done)
    }
}

/// The seed of draw `draw` of attempt `k`: every draw its own sensor noise and random start.
fn attempt_seed(seed: u64, k: usize, draw: usize) -> u64 {
    let mix = (k as u64 + 1).wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ (draw as u64).rotate_left(32);
    seed ^ mix
}
