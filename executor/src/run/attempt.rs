//! One attempt at a plan step: the perception-action cycle of its bound skill, in three stages a
//! control period, until the step's effects are observed or the attempt ends otherwise.
//!
//! 1. [`Run::end_of_attempt`]: whether the attempt is over (effects observed, the rest of the
//!    plan violated long enough, a stop, the run's or the binding's time-out, no progress).
//! 2. [`Run::next_command`]: what to command this period (finish a gripper command, continue the
//!    paper's movement, or infer a new movement).
//! 3. [`Run::step`] and [`Run::observe`]: command the robot, advance one period, abstract.
//!
//! The counts an attempt reports ride in its [`Tally`], not in the return values of each stage.

use nalgebra::Vector3;
use skills::Skill;

use crate::binding::{Binding, BindingKind};
use crate::monitor::{Effects, Step};
use crate::observer::MovementRecord;
use crate::report::ActionOutcome;
use crate::robot::clip_displacement;

use super::{Execution, Run};

/// A violation of what the rest of the plan needs must persist this long (seconds) before it
/// interrupts: the skill's own movement makes facts about the end-effector flicker.
const SETTLE: f64 = 0.5;

/// What an attempt did: control periods stepped, movements the skill inferred, and how many of
/// those came from the neighbour fallback.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub(super) struct Tally {
    pub steps: usize,
    pub movements: usize,
    pub fallback: usize,
}

/// How an action attempt ended, before it becomes an [`ActionReport`](crate::report::ActionReport).
#[derive(Debug)]
pub(super) struct Attempt {
    pub outcome: ActionOutcome,
    pub reason: Option<String>,
    /// The skill had no data for the high-level states: the same state would stall it again.
    pub no_data: bool,
    /// The step's reference point is beyond the arm's reach: no attempt in this state can work.
    pub unreachable: bool,
    pub tally: Tally,
}

impl Attempt {
    pub fn new(outcome: ActionOutcome, reason: Option<String>) -> Self {
        Self { outcome, reason, no_data: false, unreachable: false, tally: Tally::default() }
    }

    fn ended(outcome: ActionOutcome, why: impl Into<String>) -> Self {
        Self::new(outcome, Some(why.into()))
    }

    fn done() -> Self {
        Self::new(ActionOutcome::Done, None)
    }
}

/// Progress of the running action towards its skill's demonstrated end.
#[derive(Debug)]
struct Progress {
    best: f64,
    since: f64,
}

impl Progress {
    fn new(time: f64) -> Self {
        Self { best: f64::INFINITY, since: time }
    }

    fn reset(&mut self, time: f64) {
        *self = Self::new(time);
    }

    /// Records a distance to the target; progress is an improvement of at least 3 mm.
    fn update(&mut self, distance: f64, time: f64) {
        if distance < self.best - 0.003 {
            self.best = distance;
            self.since = time;
        }
    }
}

/// The step's skill (and its name), and the effect it is asked for.
struct SkillUse<'e> {
    name: &'e str,
    skill: &'e Skill,
    effect: String,
}

/// What an attempt fixes as it starts.
struct Setup<'e> {
    /// `None` for a wait: nothing moves, the effects are awaited.
    skill: Option<SkillUse<'e>>,
    /// The tool point's offset from the end-effector, measured once as the action starts (the
    /// held object moves with the hand), as learning measures it at a demonstration's start.
    tool_offset: Vector3<f64>,
    /// Where the skill's demonstrations ended, relative to the reference.
    end_relation: Vector3<f64>,
    label: String,
    start: f64,
}

/// What changes from one period of an attempt to the next.
struct Cycle {
    tally: Tally,
    progress: Progress,
    /// The facts changed in the last period (the end checks need recomputing).
    changed: bool,
    /// A gripper command is carried out to the end before the next inference, as a movement is
    /// in the paper: otherwise an ambiguous bin flips open/closed every cycle and the gripper
    /// never crosses its threshold.
    gripper_target: Option<f64>,
    /// Since when, and how, the observed facts violate what the rest of the plan needs.
    violation: Option<(f64, String)>,
    /// Execution::Paper: what is left of the movement being executed, and its openness.
    unexecuted: Option<(Vector3<f64>, f64)>,
}

/// One period's command: a displacement and an openness, and the movement it came from.
type Command = ((Vector3<f64>, f64), Option<MovementRecord>);

impl<'a> Run<'a> {
    /// The perception-action cycle of one action, until it ends.
    pub(super) fn attempt(
        &mut self,
        binding: &Binding,
        step: &Step,
        effects: &Effects,
        rest: &[Step],
        check_goal: bool,
        index: usize,
    ) -> Attempt {
        let setup = match self.set_up(binding, step) {
            Ok(setup) => setup,
            Err(attempt) => return attempt,
        };
        let mut cycle = Cycle {
            tally: Tally::default(),
            progress: Progress::new(setup.start),
            changed: true,
            gripper_target: None,
            violation: None,
            unexecuted: None,
        };
        loop {
            let next =
                match self.end_of_attempt(&mut cycle, &setup, binding, effects, rest, check_goal) {
                    Some(end) => Err(end),
                    None => self.next_command(&mut cycle, &setup, binding, step),
                };
            let ((displacement, openness), record) = match next {
                Ok(command) => command,
                Err(mut end) => {
                    end.tally = cycle.tally;
                    return end;
                }
            };
            if self.step(displacement, openness, index, record.as_ref()) {
                cycle.progress.reset(self.time());
            }
            cycle.tally.steps += 1;
            cycle.changed = self.observe();
            if cycle.changed {
                cycle.progress.reset(self.time());
            }
        }
    }

    /// The skill, tool offset and end relation of the attempt; an attempt that cannot start
    /// (a missing skill or tool, an object out of reach) ends here.
    fn set_up(&self, binding: &Binding, step: &Step) -> Result<Setup<'a>, Attempt> {
        let exec = self.exec;
        let label = step.to_string();
        let skill = match &binding.kind {
            BindingKind::Skill { skill, .. } => {
                match (
                    exec.skills.get_key_value(skill),
                    binding.reference(&step.args),
                    binding.effect(&step.args),
                ) {
                    (Some((name, skill)), Some(_), Some(effect)) => {
                        Some(SkillUse { name, skill, effect })
                    }
                    _ => {
                        let why =
                            format!("{label}: the binding's skill, reference or effect is missing");
                        return Err(Attempt::ended(ActionOutcome::Stalled, why));
                    }
                }
            }
            BindingKind::Wait => None,
        };
        let tool_offset = match binding.tool(&step.args) {
            None => Vector3::zeros(),
            Some(tool) => match self.snapshot.object(tool) {
                Some(o) => o.position - self.snapshot.end_effector,
                None => {
                    let why =
                        format!("the held object `{tool}` (the binding's tool) is not observed");
                    return Err(Attempt::ended(ActionOutcome::Stalled, why));
                }
            },
        };
        // An object beyond the arm's reach (carried off the table) cannot be acted on in this
        // state, however often the skill tries. Near the limit it may still be: the hand may
        // take a container by its near side, and the gripper closes within its grasp tolerance.
        if skill.is_some()
            && let Ok(point) = binding.reference_position(&step.args, &self.snapshot)
        {
            let distance = (point - self.limits.shoulder).norm();
            let object = binding.reference(&step.args).unwrap_or_default();
            let size = self.snapshot.object(object).map_or(0.0, |o| o.radius);
            if distance > self.limits.reach + size + self.limits.grasp_tolerance {
                let why = format!(
                    "`{object}` is {distance:.2} m from the shoulder, beyond the arm's reach of \
                     {:.2} m",
                    self.limits.reach
                );
                return Err(Attempt {
                    unreachable: true,
                    ..Attempt::ended(ActionOutcome::Stalled, why)
                });
            }
        }
        let end_relation = skill
            .as_ref()
            .and_then(|s| s.skill.end_relation(&s.effect))
            .unwrap_or_else(Vector3::zeros);
        Ok(Setup { skill, tool_offset, end_relation, label, start: self.time() })
    }

    /// Whether the attempt is over this period, and how it ended.
    fn end_of_attempt(
        &self,
        cycle: &mut Cycle,
        setup: &Setup<'_>,
        binding: &Binding,
        effects: &Effects,
        rest: &[Step],
        check_goal: bool,
    ) -> Option<Attempt> {
        if cycle.changed {
            if effects.hold_in(&self.facts) {
                return Some(Attempt::done());
            }
            let expected = effects.applied_to(&self.facts);
            cycle.violation = match self.exec.monitor.check_rest(&expected, rest, check_goal) {
                Ok(()) => None,
                Err(why) => {
                    Some((cycle.violation.take().map_or(self.time(), |(t, _)| t), why.to_string()))
                }
            };
        }
        let now = self.time();
        if let Some((since, why)) = &cycle.violation
            && now - since >= SETTLE
        {
            let why = format!("the observed facts left what the rest of the plan needs: {why}");
            return Some(Attempt::ended(ActionOutcome::Interrupted, why));
        }
        if let Some(why) = self.halted() {
            return Some(Attempt::ended(ActionOutcome::Interrupted, why));
        }
        // The run's own bound holds inside an action too, whatever the binding's time-out.
        if now >= self.config.max_time {
            let why = format!("the run reached its time limit ({} s)", self.config.max_time);
            return Some(Attempt::ended(ActionOutcome::TimedOut, why));
        }
        if now - setup.start > binding.timeout {
            let why = format!(
                "{} s passed without observing {}",
                binding.timeout,
                effects.missing(&self.facts)
            );
            return Some(Attempt::ended(ActionOutcome::TimedOut, why));
        }
        if setup.skill.is_some() && now - cycle.progress.since > binding.patience {
            let why = format!("no progress for {} s", binding.patience);
            return Some(Attempt::ended(ActionOutcome::Stalled, why));
        }
        None
    }

    /// What to command this period; a skill that infers nothing ends the attempt.
    fn next_command(
        &mut self,
        cycle: &mut Cycle,
        setup: &Setup<'_>,
        binding: &Binding,
        step: &Step,
    ) -> Result<Command, Attempt> {
        let openness = self.snapshot.openness;
        if cycle.gripper_target.is_some_and(|t| (openness - t).abs() < 0.5) {
            cycle.gripper_target = None;
        }
        let Some(skill) = &setup.skill else {
            return Ok(((Vector3::zeros(), self.held_openness()), None));
        };
        if let Some(target) = cycle.gripper_target {
            return Ok(((Vector3::zeros(), target), None));
        }
        // The paper's execution: the inferred movement goes on until it is done.
        if let Some((remaining, openness)) = cycle.unexecuted.filter(|(d, _)| d.norm() > 1e-9) {
            let (now, rest) = self.split(remaining);
            cycle.unexecuted = Some((rest, openness));
            return Ok(((now, openness), None));
        }
        self.infer_command(cycle, setup, skill, binding, step)
    }

    /// One cycle's part of a movement (the speed limit's reach), and what is left of it.
    fn split(&self, d: Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let now = clip_displacement(d, self.limits.speed_limit * self.robot.period());
        (now, d - now)
    }

    /// The skill's movement for the observed world, as this period's command.
    fn infer_command(
        &mut self,
        cycle: &mut Cycle,
        setup: &Setup<'_>,
        skill: &SkillUse<'_>,
        binding: &Binding,
        step: &Step,
    ) -> Result<Command, Attempt> {
        let now = self.time();
        let snapshot = &self.snapshot;
        let reference = binding
            .reference_position(&step.args, snapshot)
            .map_err(|why| Attempt::ended(ActionOutcome::Stalled, why))?;
        let input = crate::cycle::InferInput {
            args: &step.args,
            effect: &skill.effect,
            reference,
            tool_offset: setup.tool_offset,
            facts: &self.facts,
            snapshot,
            limits: &self.limits,
            time_step: self.robot.period(),
            rim_guard: self.config.execution.rim_guard(),
            fallback: self.config.fallback,
            repellers: self.config.repellers,
        };
        let mut visit = None;
        let inferred =
            crate::cycle::infer(skill.skill, binding, &input, &mut self.states, &mut visit);
        if let Some(visit) = visit {
            self.coverage.count(skill.name, visit);
        }
        let inferred = inferred.map_err(|stall| {
            let why = format!("the skill inferred no movement: {stall}");
            // Only the relation state depends on where the arm happens to be.
            let no_data = !matches!(stall, skills::skill::Stall::UnseenRelation { .. });
            Attempt { no_data, ..Attempt::ended(ActionOutcome::Stalled, why) }
        })?;
        let m = &inferred.movement;
        let tool_point = snapshot.end_effector + setup.tool_offset;
        tracing::trace!(
            t = now,
            action = %setup.label,
            delta = ?(tool_point - reference).as_slice(),
            network = %m.network,
            fallback = ?m.fallback,
            displacement = ?m.displacement.as_slice(),
            openness = m.openness,
            gripper = snapshot.openness,
            "movement"
        );
        cycle.tally.movements += 1;
        if m.fallback.is_some() {
            cycle.tally.fallback += 1;
        }
        cycle.progress.update((tool_point - (reference + setup.end_relation)).norm(), now);
        if snapshot.gripper_open() != (m.openness >= skills::augmentation::OPEN_THRESHOLD) {
            cycle.progress.reset(now);
            cycle.gripper_target = Some(m.openness);
        }
        let network =
            if inferred.guarded { "rim-guard".to_string() } else { m.network.to_string() };
        let record = MovementRecord {
            action: setup.label.clone(),
            network,
            fallback: m.fallback.is_some(),
            displacement: inferred.displacement.into(),
            openness: m.openness,
        };
        let mut displacement = inferred.displacement;
        if self.config.execution == Execution::Paper {
            let (now, rest) = self.split(displacement);
            cycle.unexecuted = Some((rest, m.openness));
            displacement = now;
        }
        Ok(((displacement, m.openness), Some(record)))
    }
}
