//! One perception-action cycle: observe the world, abstract it into facts, value the skill's
//! high-level states, infer the movement (with the rim guard under it) and step the world.
//!
//! `infer` is the inference half the run loop and [`ActionCycle`] share; [`ActionCycle`] runs
//! the whole cycle by hand, for benchmarks and custom loops, without the run's bookkeeping
//! (progress and time-outs, gripper completion, rest-of-plan checks, observers).

use std::collections::BTreeMap;

use nalgebra::Vector3;
use skills::{Movement, Skill, skill::Stall};

use crate::binding::{Binding, BindingKind};
use crate::error::{Error, Result};
use crate::executor::Executor;
use crate::facts::FactSet;
use crate::monitor::Step;
use crate::robot::{ArmLimits, Robot, RobotError, SimulatedRobot, clip_displacement, limits_of};
use crate::snapshot::Snapshot;

/// Why one hand-stepped cycle moved nothing.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum CycleError {
    /// The skill inferred no movement (the robot was not commanded).
    #[error("{0}")]
    Stall(Stall),
    /// The robot could not observe or obey.
    #[error(transparent)]
    Robot(#[from] RobotError),
}

impl From<Stall> for CycleError {
    fn from(stall: Stall) -> Self {
        Self::Stall(stall)
    }
}

/// A movement as the executor commands it.
#[derive(Debug, Clone)]
pub(crate) struct Inferred {
    pub movement: Movement,
    /// The displacement to command: the skill's, or the rim guard's replacement.
    pub displacement: Vector3<f64>,
    pub guarded: bool,
}

/// What one inference reads besides the skill and its binding.
pub(crate) struct InferInput<'a> {
    pub args: &'a [String],
    pub effect: &'a str,
    pub reference: Vector3<f64>,
    /// From the end-effector to the point the relation is measured from (zero without a
    /// binding `tool`).
    pub tool_offset: Vector3<f64>,
    pub facts: &'a FactSet,
    pub snapshot: &'a Snapshot,
    pub limits: &'a ArmLimits,
    pub time_step: f64,
    /// Whether the rim guard may replace the movement.
    pub rim_guard: bool,
    /// How the skill answers configurations the demonstrations did not visit.
    pub fallback: skills::fallback::Fallback,
    /// Whether containers' walls repel the movement (`repeller.rs`).
    pub repellers: bool,
}

/// The skill's next movement for the observed world; `states` is a reused buffer. `visit` is
/// set to the configuration the observation visits, when the skill got as far as the relation
/// (also when it then stalled).
pub(crate) fn infer(
    skill: &Skill,
    binding: &Binding,
    input: &InferInput<'_>,
    states: &mut BTreeMap<String, String>,
    visit: &mut Option<skills::skill::Visit>,
) -> std::result::Result<Inferred, Stall> {
    let snapshot = input.snapshot;
    binding.states_into(input.args, input.facts, snapshot, states);
    let observation = skills::skill::SkillInput {
        end_effector: snapshot.end_effector + input.tool_offset,
        reference: input.reference,
        openness: snapshot.openness,
        states: std::mem::take(states),
    };
    let answer = skill.next_movement_with(&observation, input.effect, input.fallback);
    *visit = skill.visit(&observation, input.effect).ok();
    *states = observation.states;
    let movement = answer?;
    let max_step = input.limits.speed_limit * input.time_step;
    let repelled = if input.repellers {
        crate::repeller::repel(
            snapshot,
            input.limits.radius,
            input.reference,
            movement.displacement,
        )
    } else {
        movement.displacement
    };
    let guarded = if input.rim_guard {
        crate::guard::keep_clear_of_rims(
            snapshot,
            input.limits.radius,
            max_step,
            input.reference,
            repelled,
        )
    } else {
        None
    };
    Ok(Inferred { displacement: guarded.unwrap_or(repelled), guarded: guarded.is_some(), movement })
}

/// The perception-action cycle of one plan step, stepped by hand ([`Executor::action_cycle`]),
/// on the simulator or any other [`Robot`].
#[derive(Debug, Clone)]
pub struct ActionCycle<'a, R: Robot = SimulatedRobot> {
    exec: &'a Executor,
    binding: &'a Binding,
    skill: &'a Skill,
    step: Step,
    /// From the end-effector to the binding's tool point, measured when the cycle was made.
    tool_offset: Vector3<f64>,
    effect: String,
    robot: R,
    snapshot: Snapshot,
    limits: ArmLimits,
    bits: crate::perception::FactBits,
    facts: FactSet,
    states: BTreeMap<String, String>,
}

impl Executor {
    /// The cycle of plan step `step` (`(grasp croissant dish)`) in a fresh world built from the
    /// scene (`seed` seeds its sensor noise). The step must be bound to a skill and applicable
    /// in the observed facts.
    pub fn action_cycle(&self, step: &str, seed: u64) -> Result<ActionCycle<'_>> {
        self.action_cycle_on(SimulatedRobot::new(&self.scene, seed, None), step)
    }

    /// [`Executor::action_cycle`] on `robot`.
    pub fn action_cycle_on<R: Robot>(
        &self,
        mut robot: R,
        step: &str,
    ) -> Result<ActionCycle<'_, R>> {
        let parsed = Step::parse(step)
            .ok_or_else(|| Error::step(step, "not a plan step `(action arg …)`"))?;
        let binding = self
            .bindings
            .get(&parsed.name)
            .ok_or_else(|| Error::step(&parsed, "names no bound action"))?;
        let BindingKind::Skill { skill, .. } = &binding.kind else {
            return Err(Error::step(&parsed, "is a `wait` action: no skill moves"));
        };
        // Every skill a binding names is loaded with the executor.
        let skill = self
            .skills
            .get(skill)
            .ok_or_else(|| Error::step(&parsed, format!("its skill `{skill}` is not loaded")))?;
        let Some(effect) = binding.effect(&parsed.args) else {
            return Err(Error::step(&parsed, "is a `wait` action: no skill moves"));
        };
        let mut snapshot = Snapshot::empty();
        robot.observe(&mut snapshot)?;
        if let Err(why) = binding.reference_position(&parsed.args, &snapshot) {
            return Err(Error::step(&parsed, why));
        }
        let tool_offset = match binding.tool(&parsed.args) {
            None => Vector3::zeros(),
            Some(tool) => match snapshot.object(tool) {
                Some(o) => o.position - snapshot.end_effector,
                None => {
                    let why =
                        format!("the held object `{tool}` (the binding's tool) is not observed");
                    return Err(Error::step(&parsed, why));
                }
            },
        };
        let mut bits = crate::perception::FactBits::default();
        self.perception.evaluate(&snapshot, &mut bits);
        let facts = self.perception.facts_of(&bits);
        self.monitor.check_step(&facts, &parsed)?;
        robot.set_phase(Some(&parsed.name));
        Ok(ActionCycle {
            exec: self,
            binding,
            skill,
            step: parsed,
            tool_offset,
            effect,
            robot,
            snapshot,
            limits: limits_of(&self.scene),
            bits,
            facts,
            states: BTreeMap::new(),
        })
    }
}

impl<R: Robot> ActionCycle<'_, R> {
    /// One cycle: observe (fresh sensor noise), abstract into facts, value the high-level
    /// states, infer the movement and step the world with it. Returns the commanded
    /// displacement (clipped to the speed limit), or why the skill inferred none (the world is
    /// not stepped then) or the robot failed.
    pub fn cycle(&mut self) -> std::result::Result<Vector3<f64>, CycleError> {
        self.robot.observe(&mut self.snapshot)?;
        let snapshot = &self.snapshot;
        if self.exec.perception.evaluate(snapshot, &mut self.bits) {
            self.facts = self.exec.perception.facts_of(&self.bits);
        }
        // Checked when the cycle was made: the reference point exists.
        let reference =
            self.binding.reference_position(&self.step.args, snapshot).unwrap_or_default();
        let input = InferInput {
            args: &self.step.args,
            effect: &self.effect,
            reference,
            tool_offset: self.tool_offset,
            facts: &self.facts,
            snapshot,
            limits: &self.limits,
            rim_guard: true,
            fallback: skills::fallback::Fallback::Default,
            repellers: true,
            time_step: self.robot.period(),
        };
        let inferred = infer(self.skill, self.binding, &input, &mut self.states, &mut None)?;
        let max = self.limits.speed_limit * self.robot.period();
        let displacement = clip_displacement(inferred.displacement, max);
        self.robot.move_end_effector(displacement)?;
        self.robot.drive_gripper(inferred.movement.openness)?;
        // The cycle reports no perturbations: the world it is built on has no schedule.
        self.robot.advance(&mut Vec::new())?;
        Ok(displacement)
    }

    /// The facts observed at the last cycle.
    pub fn facts(&self) -> &FactSet {
        &self.facts
    }

    /// Simulated seconds since the world was built.
    pub fn time(&self) -> f64 {
        self.robot.time()
    }
}
