//! The perception-action loop: execute a plan step by step with the bound skills, watching the
//! observed facts, and replan from them when a skill stalls, a precondition fails or the world
//! leaves what the rest of the plan needs.

use std::collections::{BTreeMap, VecDeque};
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};

use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use sim::perturbation::{RandomPerturbations, Schedule};

use crate::binding::StartPose;
use crate::error::{Error, Result};
use crate::executor::Executor;
use crate::facts::FactSet;
use crate::monitor::{Ban, Effects, Step};
use crate::observer::{MovementRecord, RunObserver, RunStart};
use crate::report::{
    ActionOutcome, ActionReport, KnockReport, PerturbationReport, Replan, RunReport,
};
use crate::robot::{ArmLimits, Robot, RobotError, SimulatedRobot, clip_displacement};

mod attempt;

use crate::snapshot::Snapshot;
use attempt::{Attempt, Tally};

/// Why a run that was told to stop ended.
const STOPPED: &str = "the run was stopped (SIGINT or SIGTERM)";

/// Which perturbations the simulated world applies during a run (a real robot is perturbed by
/// the world itself).
#[derive(Debug, Clone, Default, PartialEq)]
pub enum PerturbationSource {
    #[default]
    /// No perturbations.
    None,
    /// A schedule built into the simulator (`croissant-and-pan-moved`, …).
    Named(String),
    /// A schedule file (YAML).
    File(PathBuf),
    /// Random perturbations drawn from the run's seed.
    Random(RandomPerturbations),
}

impl PerturbationSource {
    /// The perturbations a user names: `random` (`random_count` drawn per run), a schedule
    /// file when `spec` names one, else a built-in schedule's name (checked when the run
    /// starts).
    pub fn parse(spec: &str, random_count: usize) -> Self {
        match spec {
            "random" => Self::Random(sim::perturbation::RandomPerturbations {
                count: random_count,
                ..sim::perturbation::RandomPerturbations::default()
            }),
            v if std::path::Path::new(v).is_file() => Self::File(v.into()),
            name => Self::Named(name.to_owned()),
        }
    }
}

/// How to run.
#[derive(Debug, Clone, PartialEq)]
pub struct RunConfig {
    /// Seeds the sensor noise, the random start poses and random perturbations.
    pub seed: u64,
    /// Which perturbations the simulator applies ([`Executor::simulated_robot`]).
    pub perturbations: PerturbationSource,
    /// Replans allowed before the run gives up.
    pub max_replans: usize,
    /// Put the end-effector at a random pose before the actions whose binding asks for it
    /// (`start: random`, paper 4.2.3).
    pub random_starts: bool,
    /// Execute this plan first instead of planning (to force an action early, as the paper
    /// forced the grasp of a still-cold croissant). Its steps are checked, not trusted.
    pub forced_plan: Option<Vec<Step>>,
    /// The run ends after this many seconds on the robot's clock.
    pub max_time: f64,
    /// How inferred movements are executed.
    pub execution: Execution,
    /// How a skill answers a relation configuration the demonstrations did not visit
    /// ([`skills::Skill::next_movement_with`]): the default rule, the paper's ±1-bin mean, or
    /// not at all (the ablations of issues 11 and 26).
    pub fallback: skills::fallback::Fallback,
    /// Whether containers' walls bend the skills' movements away before the hand touches them
    /// (`repeller.rs`, issue 11); on by default, off for the ablation.
    pub repellers: bool,
}

/// How the loop executes the skill's inferred movements (issue 11's ablation).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Execution {
    /// Infer again every control cycle and command the movement clipped to one cycle's reach
    /// (the speed limit), with the rim guard under it.
    #[default]
    PerCycle,
    /// Infer again every control cycle, without the rim guard.
    PerCycleUnguarded,
    /// As the paper does it: execute each inferred movement in full, cycle by cycle at the
    /// speed limit, before the next inference; no rim guard.
    Paper,
}

impl Execution {
    /// Whether the rim guard runs under the skill.
    pub fn rim_guard(self) -> bool {
        self == Self::PerCycle
    }
}

impl Default for RunConfig {
    fn default() -> Self {
        Self {
            seed: 0,
            perturbations: PerturbationSource::None,
            max_replans: 5,
            random_starts: true,
            forced_plan: None,
            max_time: 600.0,
            execution: Execution::PerCycle,
            fallback: skills::fallback::Fallback::Default,
            repellers: true,
        }
    }
}

/// One run in progress.
struct Run<'a> {
    exec: &'a Executor,
    config: &'a RunConfig,
    robot: &'a mut dyn Robot,
    /// What the robot observed last.
    snapshot: Snapshot,
    limits: ArmLimits,
    /// The first error the robot gave: the run ends at the next check, then fails with it.
    fault: Option<RobotError>,
    /// Reused buffer for the perturbations of one period.
    perturbed: Vec<PerturbationReport>,
    /// What the arm knocked off its support so far.
    knocked: Vec<KnockReport>,
    rng: ChaCha8Rng,
    bits: crate::perception::FactBits,
    facts: FactSet,
    actions: Vec<ActionReport>,
    replans: Vec<Replan>,
    perturbations: Vec<PerturbationReport>,
    steps: usize,
    observer: &'a mut dyn RunObserver,
    /// Set from outside (a signal handler) to end the run at the next control cycle.
    stop: &'a AtomicBool,
    /// Reused buffers for the skill's observation.
    states: BTreeMap<String, String>,
    /// Steps whose skill found no data in a state, not to be planned again in it.
    bans: Vec<Ban>,
    /// The configurations the skills' inferences visited.
    coverage: crate::coverage::CoverageTally,
    /// The gripper's last command, which moves between actions hold: a physical gripper closed
    /// on a food stops at its width, and commanding that observed width would stop squeezing it.
    commanded_openness: Option<f64>,
}

/// What one run drives and reports to.
struct Drive<'a> {
    robot: &'a mut dyn Robot,
    config: &'a RunConfig,
    observer: &'a mut dyn RunObserver,
    stop: &'a AtomicBool,
}

impl Executor {
    /// Runs the problem once in a fresh simulated world.
    pub fn run(&self, config: &RunConfig, observer: &mut dyn RunObserver) -> Result<RunReport> {
        self.run_until(config, observer, &AtomicBool::new(false))
    }

    /// [`Executor::run`] that ends early, at the next control cycle, once `stop` is set (by a
    /// SIGINT handler, say): the arm is left still, the report says why, and the observers get
    /// their `finished` event, so a recording is complete.
    pub fn run_until(
        &self,
        config: &RunConfig,
        observer: &mut dyn RunObserver,
        stop: &AtomicBool,
    ) -> Result<RunReport> {
        let mut robot = self.simulated_robot(config)?;
        self.run_on(&mut robot, config, observer, stop)
    }

    /// The scene's simulated world for a run of `config`: its seed drives the sensor noise, its
    /// perturbations are scheduled in the world.
    pub fn simulated_robot(&self, config: &RunConfig) -> Result<SimulatedRobot> {
        Ok(SimulatedRobot::new(&self.scene, config.seed, self.schedule(config)?))
    }

    /// The perturbation schedule of a run of `config` on this scene (`None` without
    /// perturbations): what any robot that applies the simulator's schedules (the simulator,
    /// the physics world) installs.
    pub fn schedule(&self, config: &RunConfig) -> Result<Option<Schedule>> {
        Ok(match &config.perturbations {
            PerturbationSource::None => None,
            PerturbationSource::Named(name) => Some(Schedule::named(name, &self.scene)?),
            PerturbationSource::File(path) => Some(Schedule::from_yaml_file(path, &self.scene)?),
            PerturbationSource::Random(spec) => {
                Some(Schedule::random(&self.scene, config.seed ^ 0x5eed_cafe, spec))
            }
        })
    }

    /// Runs the problem once on `robot`, as [`Executor::run_until`] does on the simulator:
    /// observe, check the observed facts against `:init`, plan, execute with replanning. Every
    /// way the run ends (the goal, a give-up, `stop`, an error) ends with [`Robot::stop`]; an
    /// error of the robot's ends the run (observers finished) and is returned.
    /// `config.perturbations` is not read: it is the simulator's ([`Executor::simulated_robot`]).
    pub fn run_on(
        &self,
        robot: &mut dyn Robot,
        config: &RunConfig,
        observer: &mut dyn RunObserver,
        stop: &AtomicBool,
    ) -> Result<RunReport> {
        let result = self.drive(Drive { robot: &mut *robot, config, observer, stop });
        let stopped = robot.stop();
        let report = result?;
        stopped?;
        Ok(report)
    }

    fn drive(&self, Drive { robot, config, observer, stop }: Drive<'_>) -> Result<RunReport> {
        let mut snapshot = Snapshot::empty();
        let mut perturbed = Vec::new();
        let (bits, facts) = self
            .settled_observation(&mut *robot, &mut snapshot, &mut perturbed)?
            .map_err(|message| Error::WorldMismatch {
            problem: self.files.problem.clone(),
            readings: SETTLE_READINGS,
            message,
        })?;
        let mut run = Run::new(self, config, robot, snapshot, (bits, facts), observer, stop);
        run.perturbations = perturbed;
        let report = run.execute(config.forced_plan.clone())?;
        match run.fault.take() {
            Some(fault) => Err(fault.into()),
            None => Ok(report),
        }
    }
}

/// Observations the initial facts are settled over when the first one disagrees with `:init`:
/// sensor noise flickers a fact near its threshold (5 mm of noise did in 2 of 20 kitchen runs),
/// the world itself disagreeing persists. Nine at 50 Hz: 0.16 s of waiting.
pub const SETTLE_READINGS: usize = 9;

impl Executor {
    /// The robot's first observation into `snapshot`, abstracted into facts: taken as it reads
    /// when it agrees with the problem's `:init`; else settled, fact by fact, over
    /// [`SETTLE_READINGS`] observations one control period apart (the majority of them). The
    /// inner error: how the settled facts still disagree. Perturbations the world applied
    /// meanwhile go to `perturbed`.
    pub(crate) fn settled_observation(
        &self,
        robot: &mut dyn Robot,
        snapshot: &mut Snapshot,
        perturbed: &mut Vec<crate::report::PerturbationReport>,
    ) -> Result<std::result::Result<(crate::perception::FactBits, FactSet), String>> {
        robot.observe(snapshot)?;
        let mut bits = crate::perception::FactBits::default();
        self.perception.evaluate(snapshot, &mut bits);
        let facts = self.perception.facts_of(&bits);
        if self.facts_disagree(snapshot, &facts).is_none() {
            return Ok(Ok((bits, facts)));
        }
        let mut readings = vec![bits];
        while readings.len() < SETTLE_READINGS {
            robot.advance(perturbed)?;
            robot.observe(snapshot)?;
            let mut reading = crate::perception::FactBits::default();
            self.perception.evaluate(snapshot, &mut reading);
            readings.push(reading);
        }
        let bits = crate::perception::Perception::majority(&readings);
        let facts = self.perception.facts_of(&bits);
        Ok(match self.facts_disagree(snapshot, &facts) {
            None => Ok((bits, facts)),
            Some(message) => Err(message),
        })
    }

    /// Runs plan step `step` once on `robot`, from the world as it is, with the run's own action
    /// loop (its start pose, per-cycle inference, patience, time-out and gripper completion),
    /// without planning, replanning or checking `:init` (for [`Executor::evaluate_step`]); the
    /// step's preconditions must hold, `effects` are its effects; `stop` ends it as it ends a
    /// run. The robot is stopped after.
    pub(crate) fn run_one_action(
        &self,
        robot: &mut dyn Robot,
        config: &RunConfig,
        step: &Step,
        effects: &Effects,
        stop: &AtomicBool,
    ) -> Result<ActionReport> {
        let mut snapshot = Snapshot::empty();
        robot.observe(&mut snapshot)?;
        let mut bits = crate::perception::FactBits::default();
        self.perception.evaluate(&snapshot, &mut bits);
        let facts = self.perception.facts_of(&bits);
        let mut observer = ();
        let mut run =
            Run::new(self, config, &mut *robot, snapshot, (bits, facts), &mut observer, stop);
        run.run_action(step, effects, &[], false);
        let fault = run.fault.take();
        let report = run.actions.pop();
        let stopped = robot.stop();
        if let Some(fault) = fault {
            return Err(fault.into());
        }
        stopped?;
        report.ok_or_else(|| Error::step(step, "the action loop recorded no attempt"))
    }
}

impl<'a> Run<'a> {
    /// A run on `robot` that has observed `snapshot` and abstracted it into `observed` (the
    /// perception's bits and facts); no action has run yet.
    fn new(
        exec: &'a Executor,
        config: &'a RunConfig,
        robot: &'a mut dyn Robot,
        snapshot: Snapshot,
        (bits, facts): (crate::perception::FactBits, FactSet),
        observer: &'a mut dyn RunObserver,
        stop: &'a AtomicBool,
    ) -> Self {
        Run {
            exec,
            config,
            robot,
            snapshot,
            limits: crate::robot::limits_of(&exec.scene),
            fault: None,
            perturbed: Vec::new(),
            knocked: Vec::new(),
            rng: ChaCha8Rng::seed_from_u64(config.seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ 1),
            bits,
            facts,
            actions: Vec::new(),
            replans: Vec::new(),
            perturbations: Vec::new(),
            steps: 0,
            observer,
            stop,
            states: BTreeMap::new(),
            bans: Vec::new(),
            coverage: Default::default(),
            commanded_openness: None,
        }
    }
}

impl Run<'_> {
    fn time(&self) -> f64 {
        self.robot.time()
    }

    /// Why the run must end now, if it must: a stop request or a robot error.
    fn halted(&self) -> Option<String> {
        if let Some(fault) = &self.fault {
            return Some(format!("the robot failed: {fault}"));
        }
        self.stop.load(Ordering::Relaxed).then(|| STOPPED.to_string())
    }

    /// Keeps the robot's first error; the run ends at its next check.
    fn fail(&mut self, error: RobotError) {
        tracing::warn!(%error, "the robot failed");
        self.fault.get_or_insert(error);
    }

    fn execute(&mut self, forced: Option<Vec<Step>>) -> Result<RunReport> {
        let monitor = &self.exec.monitor;
        let forced_plan = forced.is_some();
        let (initial, plan_cost): (Vec<Step>, _) = match forced {
            Some(plan) => {
                let cost = monitor.cost_of(&plan);
                (plan, cost)
            }
            None => {
                let plan = monitor.plan(&self.facts)?;
                (plan.steps.into_iter().map(|s| s.action).collect(), Some(plan.cost))
            }
        };
        let initial_labels: Vec<String> = initial.iter().map(ToString::to_string).collect();
        let files = &self.exec.files;
        tracing::debug!(seed = self.config.seed, steps = initial.len(), "run started");
        self.observer.started(&RunStart {
            problem_name: &self.exec.problem.name,
            problem_file: &files.problem,
            problem_text: &self.exec.problem_text,
            domain_file: &files.domain,
            domain_text: &self.exec.domain_text,
            plan: &initial_labels,
            plan_cost,
            unit_cost: monitor.is_unit_cost(),
            facts: &self.facts,
            world: &self.snapshot,
        });
        let mut queue: VecDeque<Step> = initial.into();
        // A forced plan is checked step by step but not against the goal: it is meant to be wrong.
        let mut check_goal = !forced_plan;
        let end_reason = loop {
            if self.exec.monitor.goal_holds(&self.facts) {
                break "the goal holds".to_string();
            }
            if let Some(why) = self.halted() {
                break why;
            }
            if self.time() >= self.config.max_time {
                break format!("the run reached its time limit ({} s)", self.config.max_time);
            }
            let cause = match queue.pop_front() {
                None => {
                    format!("the plan is done but the goal {} is not observed", self.exec.goal_text)
                }
                Some(step) => match self.exec.monitor.check_step(&self.facts, &step) {
                    Err(why) => {
                        let why = why.to_string();
                        self.record_action(
                            &step,
                            self.time(),
                            Attempt::new(ActionOutcome::PreconditionFailed, Some(why.clone())),
                        );
                        why
                    }
                    Ok(effects) => {
                        let rest: Vec<Step> = queue.iter().cloned().collect();
                        match self.run_action(&step, &effects, &rest, check_goal) {
                            None => continue,
                            Some(cause) => cause,
                        }
                    }
                },
            };
            // Nothing is replanned for a run told to stop or a robot that failed.
            if let Some(why) = self.halted() {
                break why;
            }
            if self.time() >= self.config.max_time {
                break format!(
                    "{cause}; the run reached its time limit ({} s)",
                    self.config.max_time
                );
            }
            if self.replans.len() >= self.config.max_replans {
                break format!(
                    "{cause}; no replans left (--max-replans {})",
                    self.config.max_replans
                );
            }
            let time = self.time();
            // Avoid what stalled for want of data; if nothing else reaches the goal, try anyway,
            // but never a step whose object is out of reach.
            let planned = match self.exec.monitor.plan_avoiding(&self.facts, &self.bans) {
                Ok(plan) => Ok(plan),
                Err(_) if self.bans.iter().any(|b| !b.hard) => {
                    let hard: Vec<Ban> = self.bans.iter().filter(|b| b.hard).cloned().collect();
                    self.exec.monitor.plan_avoiding(&self.facts, &hard)
                }
                Err(why) => Err(why),
            };
            match planned {
                Ok(plan) => {
                    let replan = Replan {
                        cause,
                        time,
                        new_plan: plan.steps.iter().map(|s| s.label()).collect(),
                    };
                    self.observer.replanned(&replan);
                    self.replans.push(replan);
                    queue = plan.steps.into_iter().map(|s| s.action).collect();
                    check_goal = true;
                }
                Err(why) => {
                    let replan = Replan { cause: cause.clone(), time, new_plan: Vec::new() };
                    self.observer.replanned(&replan);
                    self.replans.push(replan);
                    break format!("{cause}; replanning found {why}");
                }
            }
        };
        let goal_reached = self.exec.monitor.goal_holds(&self.facts);
        let report = RunReport {
            problem: self.exec.problem.name.clone(),
            seed: self.config.seed,
            goal_reached,
            goal: self.exec.goal_text.clone(),
            end_reason,
            initial_plan: initial_labels,
            actions: std::mem::take(&mut self.actions),
            replans: std::mem::take(&mut self.replans),
            perturbations: std::mem::take(&mut self.perturbations),
            knocked: std::mem::take(&mut self.knocked),
            coverage: self.coverage.report(),
            final_facts: self.facts.iter().map(ToString::to_string).collect(),
            final_positions: self
                .snapshot
                .objects
                .iter()
                .map(|(n, o)| (n.clone(), o.position.into()))
                .collect(),
            steps: self.steps,
            sim_time: self.time(),
        };
        self.observer.finished(&report);
        Ok(report)
    }

    fn record_action(&mut self, step: &Step, start: f64, attempt: Attempt) {
        let Tally { steps, movements, fallback } = attempt.tally;
        let report = ActionReport {
            name: step.to_string(),
            outcome: attempt.outcome,
            steps,
            sim_time: self.time() - start,
            start_time: start,
            reason: attempt.reason,
            movements,
            fallback_movements: fallback,
        };
        self.observer.action_ended(&report);
        self.actions.push(report);
    }

    /// Observes and abstracts; returns whether the facts changed.
    fn observe(&mut self) -> bool {
        if !self.look() {
            return false;
        }
        if self.exec.perception.evaluate(&self.snapshot, &mut self.bits) {
            let facts = self.exec.perception.facts_of(&self.bits);
            if facts != self.facts {
                tracing::debug!(
                    t = self.robot.time(),
                    facts = %crate::facts::format_facts(&facts),
                    ee = ?self.snapshot.end_effector.as_slice(),
                    "facts changed"
                );
                self.facts = facts;
                self.observer.facts_changed(self.robot.time(), &self.facts);
                return true;
            }
        }
        false
    }

    /// Observes into the snapshot without abstracting; false when the robot failed.
    fn look(&mut self) -> bool {
        match self.robot.observe(&mut self.snapshot) {
            Ok(()) => true,
            Err(e) => {
                self.fail(e);
                false
            }
        }
    }

    /// One control period: the end-effector commanded to move by `displacement` (clipped to the
    /// speed limit) and the gripper towards `openness`; reports the perturbations the robot
    /// saw. Returns whether a perturbation fired.
    fn step(
        &mut self,
        displacement: Vector3<f64>,
        openness: f64,
        action: usize,
        movement: Option<&MovementRecord>,
    ) -> bool {
        if self.fault.is_some() {
            return false;
        }
        let max = self.limits.speed_limit * self.robot.period();
        let displacement = clip_displacement(displacement, max);
        self.commanded_openness = Some(openness);
        let sent = self
            .robot
            .move_end_effector(displacement)
            .and_then(|()| self.robot.drive_gripper(openness))
            .and_then(|()| self.robot.advance(&mut self.perturbed));
        self.robot.take_knocks(&mut self.knocked);
        if let Err(e) = sent {
            self.fail(e);
            return false;
        }
        self.steps += 1;
        self.observer.step(&self.snapshot, action, movement);
        let fired = !self.perturbed.is_empty();
        for report in self.perturbed.drain(..) {
            self.observer.perturbed(&report);
            self.perturbations.push(report);
        }
        fired
    }

    /// The openness that holds the gripper as it is: its last command, or what it reads before
    /// any command.
    fn held_openness(&self) -> f64 {
        self.commanded_openness.unwrap_or_else(|| self.robot.arm().openness)
    }

    /// Drives the end-effector to a random start pose: up first, across, then to the height.
    fn go_to_random_start(&mut self, action: usize, label: &str) -> usize {
        let (min, max) = (self.limits.start_min, self.limits.start_max);
        let mut draw = |k: usize| {
            let (lo, hi) = (min[k], max[k]);
            if hi > lo { self.rng.random_range(lo..=hi) } else { lo }
        };
        let target = Vector3::new(draw(0), draw(1), draw(2));
        self.go_to(target, action, label)
    }

    /// Drives the end-effector to `target` at its speed limit, up first when it must rise (so
    /// nothing on the table is swept), holding the gripper as last commanded.
    fn go_to(&mut self, target: Vector3<f64>, action: usize, label: &str) -> usize {
        let openness = self.held_openness();
        let step_len = self.limits.speed_limit * self.robot.period();
        let mut steps = 0;
        for _ in 0..2000 {
            // The run's bound holds here too: an arm held still would wait out the hold.
            if self.halted().is_some() || self.time() >= self.config.max_time {
                break;
            }
            let at = self.robot.arm().position;
            let waypoint = if at.z < target.z - 0.005 && (at.xy() - target.xy()).norm() > 0.005 {
                Vector3::new(at.x, at.y, target.z)
            } else {
                target
            };
            let d = waypoint - at;
            if (target - at).norm() < 0.003 {
                break;
            }
            let d = if d.norm() > step_len { d / d.norm() * step_len } else { d };
            let record = MovementRecord {
                action: label.to_string(),
                network: "start-pose".into(),
                fallback: false,
                displacement: d.into(),
                openness,
            };
            self.look();
            self.step(d, openness, action, Some(&record));
            steps += 1;
            // Blocked by the reach limit: start from here. Held still by someone (a temporal
            // perturbation): wait it out, as the arm's controller feels the hold.
            let arm = self.robot.arm();
            if arm.position == at && d.norm() > 1e-6 && !arm.held {
                break;
            }
        }
        steps
    }

    /// Runs one action until its effects are observed; `None` when done, else the replan cause.
    fn run_action(
        &mut self,
        step: &Step,
        effects: &Effects,
        rest: &[Step],
        check_goal: bool,
    ) -> Option<String> {
        let index = self.actions.len();
        let label = step.to_string();
        let start = self.time();
        let Some(binding) = self.exec.bindings.get(&step.name) else {
            // Bindings were checked at load time; a plan step naming an unknown action is the
            // forced plan's error.
            let why = format!("{label} names no bound action");
            self.record_action(
                step,
                start,
                Attempt::new(ActionOutcome::PreconditionFailed, Some(why.clone())),
            );
            return Some(why);
        };
        self.robot.set_phase(Some(&step.name));
        self.observer.action_started(start, index, &label);
        let mut steps = 0;
        match binding.start {
            StartPose::Random if self.config.random_starts => {
                steps += self.go_to_random_start(index, &label);
            }
            StartPose::Lift(height) => {
                let target = self.robot.arm().position + Vector3::new(0.0, 0.0, height);
                steps += self.go_to(target, index, &label);
            }
            _ => {}
        }
        let mut attempt = self.attempt(binding, step, effects, rest, check_goal, index);
        attempt.tally.steps += steps;
        self.robot.set_phase(None);
        if attempt.no_data {
            self.bans.push(Ban { step: step.clone(), facts: self.facts.clone(), hard: false });
        } else if attempt.unreachable {
            self.bans.push(Ban { step: step.clone(), facts: self.facts.clone(), hard: true });
        }
        let cause = match attempt.outcome {
            ActionOutcome::Done => None,
            outcome => {
                Some(format!("{label} {outcome}: {}", attempt.reason.clone().unwrap_or_default()))
            }
        };
        self.record_action(step, start, attempt);
        cause
    }
}
