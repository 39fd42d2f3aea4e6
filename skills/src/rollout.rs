//! A closed-loop rollout of a skill over a free-space point model (no simulator): the end-effector
//! moves by the inferred displacement; the reference object stays where it is unless a
//! perturbation moves it or a replayed [`DemoEvent`] has it carried. For tests and
//! `planner skill eval`.
//!
//! The rollout executes movements as the executor's run loop does ([`RolloutExecution`]): by
//! default one control cycle at a time, the movement clipped to one cycle's reach and inferred
//! again next cycle, and given up when the relation has not come 3 mm closer to its end for the
//! run's patience; or, as in the paper, each inferred movement in full. So `skill eval` and
//! `planner run` measure the same loop.
//!
//! Replaying a demonstration's events drives the world through the skill's phases the way the
//! demonstration did: each event fires, in order, once the rollout reaches it (a state event or a
//! push's start when the relation Δ comes within [`RolloutConfig::switch_tolerance`] of the
//! relation where the demonstration had it, a state event only with the gripper the skill
//! commands as open, or as closed, as the demonstration's was then; an attachment, and a state switch right before it
//! such as a grasp's `grasped`, only within [`RolloutConfig::attach_tolerance`] of the
//! attachment's relation, as a gripper closes on what lies within its grasp tolerance; a carry's end once the object has been carried as far as demonstrated,
//! less [`RolloutConfig::object_tolerance`]). A carried (attached) object
//! moves with the end-effector, move for move; a pushed one through a one-sided contact (see
//! [`DemoEvent::CarryStart`]). The rollout succeeds once every event has fired and the effect is
//! reached: the object displaced as demonstrated (within the object tolerance) when the
//! demonstration pushed it (an executor stops at that effect, so what the demonstration did
//! afterwards, such as backing off, is not required), else the relation at the demonstrated end
//! (within [`RolloutConfig::tolerance`]). The transport of an attached object after it is
//! attached is not required (its relation to the end-effector cannot change, so the
//! relation-conditioned networks cannot steer it, and an executor stops at the attachment).

use std::collections::BTreeMap;

use nalgebra::Vector3;

use crate::{
    Error, Movement, Skill,
    demo_event::DemoEvent,
    skill::{SkillInput, Stall},
};

/// A perturbation applied before the move of step `at` (0-based).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Disturbance {
    /// The reference object is displaced by this vector.
    MoveReference {
        /// The step (0-based) before whose move it applies.
        at: usize,
        /// The displacement, metres.
        by: Vector3<f64>,
    },
    /// The end-effector is displaced by this vector.
    DisplaceEndEffector {
        /// The step (0-based) before whose move it applies.
        at: usize,
        /// The displacement, metres.
        by: Vector3<f64>,
    },
    /// The end-effector ignores the inferred moves for `steps` steps.
    Hold {
        /// The step (0-based) before whose move it applies.
        at: usize,
        /// Steps held.
        steps: usize,
    },
}

/// How a rollout executes the inferred movements.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RolloutExecution {
    /// As `planner run` does by default: infer every control cycle and move at most `max_step`
    /// (the arm's speed limit times the control period); a rollout whose distance to the
    /// demonstrated end (or, for a push, the object's to its demonstrated displacement) has not
    /// shrunk by [`PROGRESS`] for `patience` cycles ends ([`RolloutEnd::NoProgress`]), as the run
    /// stalls an action after its binding's patience.
    PerCycle {
        /// The longest move of one cycle, metres.
        max_step: f64,
        /// Cycles without progress before the rollout ends (0: never).
        patience: usize,
    },
    /// As the paper executes (and `planner run --execution paper` without the robot's cycle):
    /// each inferred movement in full before the next inference.
    WholeMoves,
}

/// The improvement that counts as progress for [`RolloutExecution::PerCycle`]'s patience (the
/// run's), metres.
pub const PROGRESS: f64 = 0.003;

/// The shipped robots' speed limit times their control period (0.5 m/s × 20 ms), metres: what
/// `planner run` moves per cycle at most.
pub const RUN_MAX_STEP: f64 = 0.01;

/// The shipped robots' `grasp_tolerance` (robot.yaml / scene.yaml), metres: a gripper closing
/// takes an object whose grasp point lies that close.
pub const RUN_GRASP_TOLERANCE: f64 = 0.025;

/// The run's default patience (4 s) in 20 ms control cycles.
pub const RUN_PATIENCE_CYCLES: usize = 200;

/// The run's default action time-out (30 s) in 20 ms control cycles: the per-cycle move limit.
pub const RUN_MAX_CYCLES: usize = 1500;

impl RolloutExecution {
    /// The run's default loop: [`RUN_MAX_STEP`] per cycle, [`RUN_PATIENCE_CYCLES`].
    pub const RUN: Self = Self::PerCycle { max_step: RUN_MAX_STEP, patience: RUN_PATIENCE_CYCLES };

    /// The default move limit of this execution: [`RUN_MAX_CYCLES`] cycles, or 60 whole moves.
    pub fn default_max_moves(self) -> usize {
        match self {
            Self::PerCycle { .. } => RUN_MAX_CYCLES,
            Self::WholeMoves => 60,
        }
    }
}

/// Parameters of a rollout.
#[derive(Debug, Clone, PartialEq)]
pub struct RolloutConfig {
    /// The rollout succeeds when ‖Δ − Δ_end‖ is at most this, metres (0.01).
    pub tolerance: f64,
    /// The most inferred moves: control cycles with [`RolloutExecution::PerCycle`] (1500, the
    /// run's 30 s time-out), movements with [`RolloutExecution::WholeMoves`] (60 there).
    pub max_moves: usize,
    /// How movements are executed ([`RolloutExecution::RUN`]: as `planner run` does).
    pub execution: RolloutExecution,
    /// The high-level states observed at the start (and at every step, unless an event
    /// changes them).
    pub states: BTreeMap<String, String>,
    /// The gripper openness at the start (100, open).
    pub openness: f64,
    /// Perturbations, applied in order.
    pub perturbations: Vec<Disturbance>,
    /// A demonstration's events to replay, in order ([`DemoSummary::events`]; none: the
    /// states stay fixed and the object is never carried).
    ///
    /// [`DemoSummary::events`]: crate::skill::DemoSummary::events
    pub events: Vec<DemoEvent>,
    /// A state event or a push's start fires within this of its relation, metres (0.02; an
    /// attachment within [`RolloutConfig::attach_tolerance`]).
    pub switch_tolerance: f64,
    /// An attachment (a grasp) takes hold within this of the relation where the demonstration's
    /// did, metres ([`RUN_GRASP_TOLERANCE`], the shipped robots' `grasp_tolerance`: the gripper
    /// takes what lies that close).
    pub attach_tolerance: f64,
    /// A carry ends this short of the demonstrated displacement, and the effect of a carry is
    /// reached within this of it, metres (0.02: wider than half the longest fine move, so
    /// that a push in a straight line cannot step over it).
    pub object_tolerance: f64,
}

/// The most moves of one rollout ([`RolloutConfig::max_moves`]).
pub const MAX_ROLLOUT_MOVES: usize = 10_000;
/// The widest rollout tolerance, metres ([`RolloutConfig::tolerance`] and the others).
pub const MAX_TOLERANCE: f64 = 1.0;

impl RolloutConfig {
    /// Checks the ranges: `tolerance` in (0, [`MAX_TOLERANCE`]] m, the switch and object
    /// tolerances in [0, [`MAX_TOLERANCE`]] m, `max_moves` ≤ [`MAX_ROLLOUT_MOVES`].
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for a tolerance out of its range (NaN included) or too many moves.
    pub fn validate(&self) -> Result<(), Error> {
        for (parameter, value, least) in [
            ("tolerance", self.tolerance, "> 0"),
            ("switch_tolerance", self.switch_tolerance, "≥ 0"),
            ("attach_tolerance", self.attach_tolerance, "≥ 0"),
            ("object_tolerance", self.object_tolerance, "≥ 0"),
        ] {
            let above_least = if least == "> 0" { value > 0.0 } else { value >= 0.0 };
            if !(above_least && value <= MAX_TOLERANCE) {
                return Err(Error::OutOfRange {
                    parameter,
                    value: value.to_string(),
                    expected: format!("a length {least} and at most {MAX_TOLERANCE} m"),
                });
            }
        }
        if let RolloutExecution::PerCycle { max_step, .. } = self.execution
            && !(max_step > 0.0 && max_step <= MAX_TOLERANCE)
        {
            return Err(Error::OutOfRange {
                parameter: "max_step",
                value: max_step.to_string(),
                expected: format!("a length > 0 and at most {MAX_TOLERANCE} m"),
            });
        }
        if self.max_moves > MAX_ROLLOUT_MOVES {
            return Err(Error::OutOfRange {
                parameter: "max_moves",
                value: self.max_moves.to_string(),
                expected: format!("0..={MAX_ROLLOUT_MOVES}"),
            });
        }
        Ok(())
    }
}

impl Default for RolloutConfig {
    fn default() -> Self {
        Self {
            tolerance: 0.01,
            max_moves: RUN_MAX_CYCLES,
            execution: RolloutExecution::RUN,
            states: BTreeMap::new(),
            openness: 100.0,
            perturbations: Vec::new(),
            events: Vec::new(),
            switch_tolerance: 0.02,
            attach_tolerance: RUN_GRASP_TOLERANCE,
            object_tolerance: 0.02,
        }
    }
}

/// How a rollout ended.
#[derive(Debug, Clone, PartialEq)]
pub enum RolloutEnd {
    /// The relation reached the demonstrated end within the tolerance.
    Reached,
    /// The move limit was hit first.
    MoveLimit,
    /// [`RolloutExecution::PerCycle`]'s patience ran out: no progress for that many cycles.
    NoProgress,
    /// The skill stalled.
    Stalled(Stall),
}

/// The record of a rollout.
#[derive(Debug, Clone, PartialEq)]
pub struct RolloutReport {
    /// End-effector positions, from the start (one more than the steps taken).
    pub path: Vec<Vector3<f64>>,
    /// The reference object's position at each entry of `path`.
    pub reference: Vec<Vector3<f64>>,
    /// The inferred moves.
    pub moves: Vec<Movement>,
    /// How it ended.
    pub end: RolloutEnd,
    /// ‖Δ − Δ_end‖ at the end, metres.
    pub final_error: f64,
    /// The demonstrated final relation Δ_end.
    pub target: Vector3<f64>,
    /// How many of [`RolloutConfig::events`] fired.
    pub events_fired: usize,
    /// How many had to fire for success (all but the trailing end of an attached carry).
    pub events_required: usize,
    /// The displacement of the reference object by carrying (zero if never carried), metres.
    pub carried: Vector3<f64>,
    /// ‖carried − demonstrated displacement‖ when a push was replayed, metres.
    pub object_error: Option<f64>,
}

impl RolloutReport {
    /// Whether the rollout reached the demonstrated end.
    pub fn succeeded(&self) -> bool {
        self.end == RolloutEnd::Reached
    }

    /// The end-effector path length, metres.
    pub fn path_length(&self) -> f64 {
        self.path.windows(2).map(|w| (w[1] - w[0]).norm()).sum()
    }

    /// The relation Δ = end-effector − reference along the path.
    pub fn relation_path(&self) -> Vec<Vector3<f64>> {
        self.path.iter().zip(&self.reference).map(|(p, r)| p - r).collect()
    }

    /// Moves answered with the neighbour fallback.
    pub fn fallback_moves(&self) -> usize {
        self.moves.iter().filter(|m| m.fallback.is_some() || m.switched).count()
    }
}

/// Runs `skill` for `effect` from the end-effector at `start` with the reference object at
/// `reference`, replaying [`RolloutConfig::events`], until the effect is reached (see the
/// module documentation), the move limit, or a stall.
///
/// # Errors
/// The skill has no demonstration of `effect`, or a parameter is out of range
/// ([`RolloutConfig::validate`]).
pub fn rollout(
    skill: &Skill,
    start: Vector3<f64>,
    reference: Vector3<f64>,
    effect: &str,
    config: &RolloutConfig,
) -> Result<RolloutReport, Error> {
    config.validate()?;
    let Some(target) = skill.end_relation(effect) else {
        return Err(Error::UnknownEffect {
            effect: effect.to_owned(),
            known: skill.effects().to_vec(),
        });
    };
    let (required, demonstrated, effect_at_event) = requirements(&config.events);
    let mut observation = SkillInput {
        end_effector: start,
        reference,
        openness: config.openness,
        states: config.states.clone(),
    };
    let mut path = vec![start];
    let mut references = vec![reference];
    let mut moves = Vec::new();
    let mut held = 0usize;
    let mut fired = 0usize;
    let mut carry: Option<Carry> = None;
    let mut carried = Vector3::zeros();
    // The end-effector's last move (zero before the first and while held).
    let mut last_move = Vector3::zeros();
    let error = |o: &SkillInput| (o.end_effector - o.reference - target).norm();
    // The best distance to the end so far and the move it was reached at (the patience).
    let mut best = (f64::INFINITY, 0usize);
    let end = loop {
        let now_fired = replay(
            &config.events[fired..],
            &mut observation,
            &mut carry,
            &mut carried,
            &last_move,
            config,
        );
        fired += now_fired;
        let step = moves.len();
        // An event is progress, as a change of the observed facts is to the run.
        if now_fired > 0 {
            best = (f64::INFINITY, step);
        }
        let object_off = demonstrated.map(|d| (carried - d).norm());
        let at_effect = match object_off {
            Some(off) => off <= config.object_tolerance,
            None => effect_at_event || error(&observation) <= config.tolerance,
        };
        if fired >= required && at_effect {
            break RolloutEnd::Reached;
        }
        if step >= config.max_moves {
            break RolloutEnd::MoveLimit;
        }
        if let RolloutExecution::PerCycle { patience, .. } = config.execution {
            let distance = error(&observation) + object_off.unwrap_or(0.0);
            if distance < best.0 - PROGRESS {
                best = (distance, step);
            } else if patience > 0 && step - best.1 >= patience {
                break RolloutEnd::NoProgress;
            }
        }
        for p in &config.perturbations {
            match *p {
                Disturbance::MoveReference { at, by } if at == step => observation.reference += by,
                Disturbance::DisplaceEndEffector { at, by } if at == step => {
                    observation.end_effector += by;
                }
                Disturbance::Hold { at, steps } if at == step => held = steps,
                _ => {}
            }
        }
        match skill.next_movement(&observation, effect) {
            Ok(m) => {
                last_move = Vector3::zeros();
                if held > 0 {
                    held -= 1;
                } else {
                    let displacement = match config.execution {
                        RolloutExecution::PerCycle { max_step, .. } => {
                            clip_to(m.displacement, max_step)
                        }
                        RolloutExecution::WholeMoves => m.displacement,
                    };
                    last_move = displacement;
                    observation.end_effector += displacement;
                    if let Some(carry) = &carry {
                        let moved = if carry.pushed {
                            carry.object_motion(&observation, &displacement, false, config)
                        } else {
                            displacement
                        };
                        observation.reference += moved;
                        carried += moved;
                    }
                }
                observation.openness = m.openness;
                moves.push(m);
            }
            Err(stall) => break RolloutEnd::Stalled(stall),
        }
        path.push(observation.end_effector);
        references.push(observation.reference);
    };
    let final_error = error(&observation);
    let object_error = demonstrated.map(|d| (carried - d).norm());
    Ok(RolloutReport {
        path,
        reference: references,
        moves,
        end,
        final_error,
        target,
        events_fired: fired,
        events_required: required,
        carried,
        object_error,
    })
}

/// Whether a gripper at `openness` counts as open.
fn gripper_open(openness: f64) -> bool {
    openness >= crate::augmentation::OPEN_THRESHOLD
}

/// `d` shortened to at most `max` long, its direction kept.
fn clip_to(d: Vector3<f64>, max: f64) -> Vector3<f64> {
    let norm = d.norm();
    if norm > max { d * (max / norm) } else { d }
}

/// How many of `events` must fire for success, the displacement a push must achieve (the
/// last pushed carry's), and whether the effect is the last required event itself. The
/// transport of a carried (attached) object is not required: once attached the relation to it
/// cannot change, so the relation-conditioned networks have nothing to steer it by, and an
/// executor stops at the attachment (a grasp's `holding`); a trailing carry end of an attached
/// carry is left out. Likewise, when the last required event is a state switch (a press's
/// `stove: on`, a release's `grasped: false`) or an attachment, the effect happened there: an
/// executor stops once it observes it, so the demonstration's movement after it (lifting the
/// hand away) is not required.
fn requirements(events: &[DemoEvent]) -> (usize, Option<Vector3<f64>>, bool) {
    let mut pushed = false;
    let mut demonstrated = None;
    let mut required = events.len();
    for (k, event) in events.iter().enumerate() {
        match event {
            DemoEvent::CarryStart { pushed: p, .. } => pushed = *p,
            DemoEvent::CarryEnd { displacement } if pushed => demonstrated = Some(*displacement),
            DemoEvent::CarryEnd { .. } if k + 1 == events.len() => required = k,
            _ => {}
        }
    }
    let effect_at_event = demonstrated.is_none()
        && matches!(
            required.checked_sub(1).map(|k| &events[k]),
            Some(DemoEvent::States { .. } | DemoEvent::CarryStart { pushed: false, .. })
        );
    (required, demonstrated, effect_at_event)
}

/// A replayed carry in progress.
struct Carry {
    /// The relation where the demonstration's carry started.
    relation: Vector3<f64>,
    /// The unit direction of the demonstrated displacement (zero if none).
    direction: Vector3<f64>,
    pushed: bool,
}

impl Carry {
    /// How a pushed object moves once the end-effector is at its new place in `observation`
    /// after moving by `last_move`:
    /// a one-sided contact along the demonstrated direction a. The object advances just
    /// enough that the relation's component along a does not pass the demonstrated contact's,
    /// and only while the end-effector is within the switch tolerance of the contact across a
    /// (else it has slipped off) and was not, before the move, past the object's centre plane
    /// (on its far side); it never follows a retreat and, after the first touch, never moves
    /// further than the end-effector's own move along a. (A carried object simply moves with
    /// every move.)
    fn object_motion(
        &self,
        observation: &SkillInput,
        last_move: &Vector3<f64>,
        first: bool,
        config: &RolloutConfig,
    ) -> Vector3<f64> {
        let a = self.direction;
        let relation = observation.end_effector - observation.reference;
        let lateral = (relation - self.relation) - a * (relation - self.relation).dot(&a);
        let advance = relation.dot(&a) - self.relation.dot(&a);
        // In contact only on the object's near half: before the move the end-effector was not
        // past the object's centre plane along a (the demonstrated contact distance past the
        // contact), where it would be on the far side and not drive the object forwards.
        let before = advance - last_move.dot(&a);
        let depth = -self.relation.dot(&a);
        // Once pushing, the pusher drives the object no further than it moved itself along a:
        // an end-effector that slipped off the face and came back in from the side does not
        // throw the object forwards by the whole overlap at once. The first touch (`first`)
        // resolves its overlap, at most the switch tolerance or one move.
        let pushed = if first { advance } else { advance.min(last_move.dot(&a)) };
        if pushed > 0.0 && before <= depth && lateral.norm() <= config.switch_tolerance {
            a * pushed
        } else {
            Vector3::zeros()
        }
    }
}

/// Fires the leading `events` whose trigger holds now; returns how many fired.
fn replay(
    events: &[DemoEvent],
    observation: &mut SkillInput,
    carry: &mut Option<Carry>,
    carried: &mut Vector3<f64>,
    last_move: &Vector3<f64>,
    config: &RolloutConfig,
) -> usize {
    let mut fired = 0;
    for (k, event) in events.iter().enumerate() {
        let relation = observation.end_effector - observation.reference;
        let near = |at: &Vector3<f64>| (relation - at).norm() <= config.switch_tolerance;
        // An attachment takes hold where a gripper would close on the object: within the
        // attach tolerance of where the demonstration's did.
        let attaches = |at: &Vector3<f64>| (relation - at).norm() <= config.attach_tolerance;
        match event {
            // A state switch followed by an attachment (a grasp's `holding`, then the lift)
            // is one physical event: the switch waits for the attachment's place.
            DemoEvent::States { relation: at, states, openness }
                if near(at)
                    && openness
                        .is_none_or(|o| gripper_open(o) == gripper_open(observation.openness))
                    && match events.get(k + 1) {
                        Some(DemoEvent::CarryStart { relation, pushed: false }) => {
                            attaches(relation)
                        }
                        _ => true,
                    } =>
            {
                for (name, value) in states {
                    observation.states.insert(name.clone(), value.clone());
                }
            }
            DemoEvent::CarryStart { relation: at, pushed } => {
                // The demonstrated displacement is the next carry end's.
                let direction = events[k..]
                    .iter()
                    .find_map(|e| match e {
                        DemoEvent::CarryEnd { displacement } => {
                            Some(displacement.try_normalize(0.0).unwrap_or_else(Vector3::zeros))
                        }
                        _ => None,
                    })
                    .unwrap_or_else(Vector3::zeros);
                let started = Carry { relation: *at, direction, pushed: *pushed };
                // A push also starts when the end-effector has reached or crossed the contact
                // in one move (it would have hit the object); the contact then resolves at once.
                let moved = if *pushed {
                    started.object_motion(observation, last_move, true, config)
                } else {
                    Vector3::zeros()
                };
                let reached = if *pushed { near(at) } else { attaches(at) };
                if !(reached || moved != Vector3::zeros()) {
                    break;
                }
                observation.reference += moved;
                *carried += moved;
                *carry = Some(started);
            }
            DemoEvent::CarryEnd { displacement } if carry.is_some() => {
                // Carried as far as demonstrated (along the demonstrated direction), less the
                // tolerance.
                let length = displacement.norm();
                let along = if length > 0.0 { carried.dot(displacement) / length } else { 0.0 };
                if along < length - config.object_tolerance {
                    break;
                }
                *carry = None;
            }
            _ => break,
        }
        fired += 1;
    }
    fired
}
