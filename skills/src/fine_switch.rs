//! The coarse/fine switch chosen from the data: instead of a hand-set `fine_within`, the skill
//! is evaluated ([`crate::evaluation::evaluate`]: closed-loop rollouts from starts around its
//! demonstrations) with each candidate distance under which the fine network answers, and
//! keeps the one with the most successes. The trials are kept in the skill file, so `planner
//! skill show` says what was chosen and why.
//!
//! ```
//! # fn main() -> Result<(), skills::Error> {
//! let demos = skills::synthetic::grasp_demos(3, 1);
//! let config = skills::SkillConfig::builder("croissant").states(["grasped"]).build()?;
//! let mut skill = skills::Skill::learn(&demos, &config)?;
//! let eval = skills::evaluation::EvalConfig { starts: 20, ..skills::evaluation::EvalConfig::default() };
//! let choice = skill.choose_fine_within(&eval)?.clone();
//! assert_eq!(choice.trials.len(), skills::fine_switch::FINE_WITHIN_CANDIDATES.len());
//! assert_eq!(skill.config().fine_within, choice.chosen);
//! // No candidate did better than the one chosen.
//! let best = choice.trials.iter().map(|t| t.successes).max();
//! assert_eq!(best, choice.trials.iter().find(|t| t.fine_within == choice.chosen).map(|t| t.successes));
//! # Ok(())
//! # }
//! ```

use serde::{Deserialize, Serialize};

use crate::{
    Error, Skill,
    evaluation::{EvalConfig, evaluate},
};

/// The distances, metres, under which the fine network may be chosen to answer: from 3 cm (the
/// maze's pushes, whose contact is 5 cm from the object, do best with the fine network only at
/// the contact) to twice the default (the maze's set skills needed 0.20 by hand).
pub const FINE_WITHIN_CANDIDATES: [f64; 8] = [0.03, 0.04, 0.05, 0.075, 0.10, 0.125, 0.15, 0.20];

/// The default `fine_within`, preferred among candidates that tie.
const DEFAULT_FINE_WITHIN: f64 = 0.10;

/// One candidate's evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FineSwitchTrial {
    /// The candidate `fine_within`, metres.
    pub fine_within: f64,
    /// Rollouts that reached their effect, over every effect.
    pub successes: usize,
    /// Rollouts run, over every effect.
    pub rollouts: usize,
}

/// The `fine_within` chosen from the data, with the evaluation of every candidate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FineSwitchChoice {
    /// The distance chosen, metres (also the skill's `config.fine_within`).
    pub chosen: f64,
    /// Rollouts per effect of each trial.
    pub starts: usize,
    /// The seed of the trials' start perturbations.
    pub seed: u64,
    /// Every candidate, in [`FINE_WITHIN_CANDIDATES`] order.
    pub trials: Vec<FineSwitchTrial>,
}

impl Skill {
    /// Evaluates the skill with each of [`FINE_WITHIN_CANDIDATES`] as its `fine_within` and keeps
    /// the one whose rollouts succeed most often (ties: the nearest to the default 0.10 m, then
    /// the smaller), if it does significantly better than the default (`beats`); else the
    /// default. The networks do not change; only the distance at which the executor and the
    /// rollouts switch from the coarse to the fine one.
    ///
    /// # Errors
    /// An invalid `eval` configuration ([`Error::OutOfRange`]).
    pub fn choose_fine_within(&mut self, eval: &EvalConfig) -> Result<&FineSwitchChoice, Error> {
        let mut trials = Vec::with_capacity(FINE_WITHIN_CANDIDATES.len());
        for candidate in FINE_WITHIN_CANDIDATES {
            self.config.fine_within = candidate;
            let reports = evaluate(self, eval)?;
            trials.push(FineSwitchTrial {
                fine_within: candidate,
                successes: reports.iter().map(|r| r.successes).sum(),
                rollouts: reports.iter().map(|r| r.starts).sum(),
            });
        }
        let preference = |t: &FineSwitchTrial| {
            let off_default = (t.fine_within - DEFAULT_FINE_WITHIN).abs();
            (
                t.successes,
                std::cmp::Reverse(ordered(off_default)),
                std::cmp::Reverse(ordered(t.fine_within)),
            )
        };
        let default =
            trials.iter().find(|t| ordered(t.fine_within) == ordered(DEFAULT_FINE_WITHIN));
        let chosen = match (trials.iter().max_by_key(|t| preference(t)), default) {
            (Some(best), Some(d))
                if !beats((best.successes, best.rollouts), (d.successes, d.rollouts)) =>
            {
                DEFAULT_FINE_WITHIN
            }
            (best, _) => best.map_or(DEFAULT_FINE_WITHIN, |t| t.fine_within),
        };
        self.config.fine_within = chosen;
        Ok(self.fine_switch.insert(FineSwitchChoice {
            chosen,
            starts: eval.starts,
            seed: eval.seed,
            trials,
        }))
    }

    /// How `fine_within` was chosen, when it was chosen from the data.
    pub fn fine_switch(&self) -> Option<&FineSwitchChoice> {
        self.fine_switch.as_ref()
    }
}

/// Whether `candidate` (successes, rollouts) succeeds significantly more often than `default`:
/// a one-sided two-proportion z-test at 5% (z > 1.645). One evaluation of 100 starts has a
/// standard error of about 4.5 points at 70% success, so a candidate a few successes ahead has
/// most likely won by the draw of starts; keeping the default then is what a run gains most from.
pub(crate) fn beats(candidate: (usize, usize), default: (usize, usize)) -> bool {
    let (k1, n1) = (candidate.0 as f64, candidate.1.max(1) as f64);
    let (k0, n0) = (default.0 as f64, default.1.max(1) as f64);
    let pooled = (k1 + k0) / (n1 + n0);
    let se = (pooled * (1.0 - pooled) * (1.0 / n1 + 1.0 / n0)).sqrt();
    let difference = k1 / n1 - k0 / n0;
    if se == 0.0 { difference > 0.0 } else { difference / se > 1.645 }
}

/// A distance as a totally ordered key (micrometres; candidates are far apart).
fn ordered(metres: f64) -> i64 {
    (metres * 1e6).round() as i64
}

#[cfg(test)]
mod tests {
    use super::beats;

    #[test]
    fn a_few_successes_more_are_not_significant() {
        assert!(!beats((72, 100), (66, 100)));
        assert!(!beats((66, 100), (66, 100)));
        assert!(!beats((60, 100), (66, 100)));
        assert!(beats((90, 100), (66, 100)));
        assert!(beats((100, 100), (3, 100)));
        // Both perfect: nothing to gain.
        assert!(!beats((100, 100), (100, 100)));
    }
}
