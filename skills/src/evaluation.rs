//! Evaluation of a skill under perturbed starts (`planner skill eval`): closed-loop rollouts over
//! the free-space point model from starts spread around each demonstrated start, each replaying
//! the events of the demonstration it starts from (its state switches and carries; see
//! [`crate::rollout::rollout`]).

use std::collections::BTreeMap;

use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use crate::{
    Error, Skill,
    rollout::{RolloutConfig, RolloutEnd, rollout},
};

/// Parameters of an evaluation.
#[derive(Debug, Clone, PartialEq)]
pub struct EvalConfig {
    /// Rollouts per effect.
    pub starts: usize,
    /// Seed of the start perturbations.
    pub seed: u64,
    /// Each start is a demonstrated start displaced uniformly within ±spread on each axis, m.
    pub spread: f64,
    /// Tolerances and move limit of each rollout (its states, openness and events come from
    /// the demo).
    pub rollout: RolloutConfig,
    /// Replay each demonstration's events (true); false holds the states and the reference
    /// object fixed throughout.
    pub replay: bool,
    /// Checked before each rollout (and, where learning uses this configuration, before each
    /// vicinity it builds): a stop ends the work with [`Error::Stopped`].
    pub stop: crate::stop::Stop,
}

/// The most rollouts per effect ([`EvalConfig::starts`]).
pub const MAX_EVAL_STARTS: usize = 10_000;
/// The widest start spread, metres ([`EvalConfig::spread`]): twice the relation range.
pub const MAX_SPREAD: f64 = 1.0;

impl EvalConfig {
    /// Checks the ranges: 1 ≤ `starts` ≤ [`MAX_EVAL_STARTS`], 0 ≤ `spread` ≤ [`MAX_SPREAD`] m,
    /// and the rollout's ([`RolloutConfig::validate`]).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] naming the parameter.
    pub fn validate(&self) -> Result<(), Error> {
        if !(1..=MAX_EVAL_STARTS).contains(&self.starts) {
            return Err(Error::OutOfRange {
                parameter: "starts",
                value: self.starts.to_string(),
                expected: format!("1..={MAX_EVAL_STARTS}"),
            });
        }
        if !(0.0..=MAX_SPREAD).contains(&self.spread) {
            return Err(Error::OutOfRange {
                parameter: "spread",
                value: self.spread.to_string(),
                expected: format!("a length in [0, {MAX_SPREAD}] m"),
            });
        }
        self.rollout.validate()
    }
}

impl Default for EvalConfig {
    fn default() -> Self {
        Self {
            starts: 100,
            seed: 0,
            spread: 0.10,
            rollout: RolloutConfig::default(),
            replay: true,
            stop: crate::stop::Stop::NEVER,
        }
    }
}

/// Mean, median and largest of a sample.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EvalSummary {
    /// The mean.
    pub mean: f64,
    /// The median.
    pub median: f64,
    /// The largest value.
    pub max: f64,
}

impl EvalSummary {
    fn of(values: &[f64]) -> Self {
        if values.is_empty() {
            return Self { mean: f64::NAN, median: f64::NAN, max: f64::NAN };
        }
        let mut sorted = values.to_vec();
        sorted.sort_by(f64::total_cmp);
        let n = sorted.len();
        let median =
            if n % 2 == 1 { sorted[n / 2] } else { 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]) };
        Self { mean: values.iter().sum::<f64>() / n as f64, median, max: sorted[n - 1] }
    }
}

/// The outcome of the rollouts of one effect.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EvalReport {
    /// The effect label.
    pub effect: String,
    /// Rollouts run.
    pub starts: usize,
    /// Rollouts that reached the effect.
    pub successes: usize,
    /// successes / starts.
    pub success_rate: f64,
    /// ‖Δ − Δ_end‖ at the end of each rollout, m.
    pub final_error: EvalSummary,
    /// ‖pushed − demonstrated displacement‖ of the reference object at the end, m, over the
    /// rollouts whose demonstration pushed it (NaN when none did).
    pub object_error: EvalSummary,
    /// Rollouts that ended before every required event of their demonstration had fired.
    pub events_missed: usize,
    /// Rollout path length / demonstrated path length.
    pub path_length_ratio: EvalSummary,
    /// RMSE from the rollout's relation path to the demonstrated one, m (successful rollouts).
    pub path_rmse: EvalSummary,
    /// Moves per rollout.
    pub moves: EvalSummary,
    /// Rollouts that ended in a stall, by reason.
    pub stalls: BTreeMap<String, usize>,
    /// Rollouts that hit the move limit.
    pub move_limit: usize,
    /// Rollouts that made no progress for the patience of a per-cycle execution
    /// ([`crate::rollout::RolloutExecution::PerCycle`]).
    pub no_progress: usize,
    /// Moves answered by the neighbour fallback or the other network, over all rollouts.
    pub fallback_moves: usize,
}

/// Root mean square distance from each point of `path` to the polyline `reference`.
pub fn rmse_to_polyline(path: &[Vector3<f64>], reference: &[Vector3<f64>]) -> f64 {
    let distance = |p: &Vector3<f64>| {
        if reference.len() == 1 {
            return (p - reference[0]).norm();
        }
        reference
            .windows(2)
            .map(|w| {
                let (a, ab) = (w[0], w[1] - w[0]);
                let t = if ab.norm_squared() > 0.0 {
                    ((p - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                (p - (a + ab * t)).norm()
            })
            .fold(f64::INFINITY, f64::min)
    };
    if path.is_empty() || reference.is_empty() {
        return 0.0;
    }
    (path.iter().map(|p| distance(p).powi(2)).sum::<f64>() / path.len() as f64).sqrt()
}

/// A start perturbation: uniform within ±`spread` on each axis (zero for a spread of 0), drawn
/// from `rng` (x, y, z in turn), as [`evaluate`] and the executor's in-world evaluation draw
/// their starts.
pub fn start_offset(rng: &mut impl Rng, spread: f64) -> Vector3<f64> {
    if spread > 0.0 {
        Vector3::new(
            rng.random_range(-spread..=spread),
            rng.random_range(-spread..=spread),
            rng.random_range(-spread..=spread),
        )
    } else {
        Vector3::zeros()
    }
}

/// Runs `config.starts` rollouts for each effect of the skill, each from a demonstrated start
/// (taken in turn) displaced within ±spread, the reference object at the origin, replaying that
/// demonstration's events unless `config.replay` is false.
///
/// # Errors
/// A parameter out of range ([`EvalConfig::validate`]), a stop ([`Error::Stopped`]).
pub fn evaluate(skill: &Skill, config: &EvalConfig) -> Result<Vec<EvalReport>, Error> {
    config.validate()?;
    let mut rng = ChaCha8Rng::seed_from_u64(config.seed);
    let mut reports = Vec::new();
    for effect in skill.effects() {
        let demos: Vec<_> = skill.demos().iter().filter(|d| d.effect == *effect).collect();
        let (mut errors, mut ratios, mut rmses, mut moves) = (vec![], vec![], vec![], vec![]);
        let (mut object_errors, mut events_missed) = (vec![], 0);
        let mut stalls = BTreeMap::new();
        let (mut successes, mut move_limit, mut no_progress, mut fallback_moves) = (0, 0, 0, 0);
        for k in 0..config.starts {
            config.stop.check()?;
            let demo = demos[k % demos.len()];
            let offset = start_offset(&mut rng, config.spread);
            let start = demo.relation_path.first().copied().unwrap_or_else(Vector3::zeros) + offset;
            let rollout_config = RolloutConfig {
                states: demo.start_states.clone(),
                openness: demo.start_openness,
                events: if config.replay { demo.events.clone() } else { Vec::new() },
                ..config.rollout.clone()
            };
            let report = rollout(skill, start, Vector3::zeros(), effect, &rollout_config)?;
            errors.push(report.final_error);
            object_errors.extend(report.object_error);
            if report.events_fired < report.events_required {
                events_missed += 1;
            }
            moves.push(report.moves.len() as f64);
            fallback_moves += report.fallback_moves();
            match &report.end {
                RolloutEnd::Reached => {
                    successes += 1;
                    if demo.path_length > 0.0 {
                        ratios.push(report.path_length() / demo.path_length);
                    }
                    rmses.push(rmse_to_polyline(&report.relation_path(), &demo.relation_path));
                }
                RolloutEnd::MoveLimit => move_limit += 1,
                RolloutEnd::NoProgress => no_progress += 1,
                RolloutEnd::Stalled(stall) => *stalls.entry(stall.to_string()).or_insert(0) += 1,
            }
        }
        reports.push(EvalReport {
            effect: effect.clone(),
            starts: config.starts,
            successes,
            success_rate: if config.starts > 0 {
                successes as f64 / config.starts as f64
            } else {
                0.0
            },
            final_error: EvalSummary::of(&errors),
            object_error: EvalSummary::of(&object_errors),
            events_missed,
            path_length_ratio: EvalSummary::of(&ratios),
            path_rmse: EvalSummary::of(&rmses),
            moves: EvalSummary::of(&moves),
            stalls,
            move_limit,
            no_progress,
            fallback_moves,
        });
    }
    Ok(reports)
}
