//! The fine network's resolution chosen from the data: instead of the default 7 relation
//! positions a side, the skill is learned with each of [`FINE_POSITIONS_CANDIDATES`] over the
//! same side, each learned skill is evaluated ([`crate::evaluation::evaluate`], in the run's loop) and the
//! one with the most successes is kept. A skill that must end precisely beside its reference
//! (the maze's sets, 7 cm from the object, where the default's 3.3 cm distance bins leave the
//! hand oscillating 1.5 cm off) needs finer bins; one whose data are sparse (a push) is better
//! with coarse ones, where more samples share each bin. The trials are kept in the skill file,
//! so `planner skill show` says what was chosen and why.
//!
//! ```
//! # fn main() -> Result<(), skills::Error> {
//! let demos = skills::synthetic::grasp_demos(3, 1);
//! let config = skills::SkillConfig::builder("croissant").states(["grasped"]).build()?;
//! let eval = skills::evaluation::EvalConfig { starts: 10, ..skills::evaluation::EvalConfig::default() };
//! let candidates = [7, 9];
//! let skill = skills::Skill::learn_choosing_fine_resolution(&demos, &config, &eval, &candidates, false)?;
//! let choice = skill.fine_resolution().expect("chosen");
//! assert_eq!(choice.trials.len(), 2);
//! assert_eq!(skill.config().fine.positions, choice.chosen);
//! # Ok(())
//! # }
//! ```

use serde::{Deserialize, Serialize};

use crate::{
    Error, Skill, SkillConfig,
    config::VicinityConfig,
    evaluation::{EvalConfig, evaluate},
};

/// The fine networks' relation positions a side (P) that `fine: auto` tries: from the default
/// 7 (3.3 cm distance bins over 0.20 m) to 17 (1.25 cm). Learning time grows with P³ (17: four
/// times the default's).
pub const FINE_POSITIONS_CANDIDATES: [usize; 6] = [7, 9, 11, 13, 15, 17];

/// One candidate's evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FineResolutionTrial {
    /// The candidate P.
    pub positions: usize,
    /// Its `fine_within`, metres (chosen for it when that was chosen from the data too).
    pub fine_within: f64,
    /// Rollouts that reached their effect, over every effect.
    pub successes: usize,
    /// Rollouts run, over every effect.
    pub rollouts: usize,
}

/// The fine network's P chosen from the data, with the evaluation of every candidate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FineResolutionChoice {
    /// The P chosen (also the skill's `config.fine.positions`).
    pub chosen: usize,
    /// Rollouts per effect of each trial.
    pub starts: usize,
    /// The seed of the trials' start perturbations.
    pub seed: u64,
    /// Every candidate, in the order tried.
    pub trials: Vec<FineResolutionTrial>,
}

impl Skill {
    /// Learns the skill once per P of `candidates` (the fine side as in `config`), evaluates
    /// each with `eval` (after choosing its `fine_within` with [`Skill::choose_fine_within`]
    /// when `choose_fine_within`), and returns the one whose rollouts succeed most often (ties:
    /// the earlier candidate; [`FINE_POSITIONS_CANDIDATES`] ascend, so the smaller P, whose
    /// bins hold more data each) if it succeeds significantly more often than the first
    /// candidate (the default P, one-sided z-test at 5%), else the first.
    ///
    /// # Errors
    /// No candidates ([`Error::OutOfRange`]), a configuration or demonstration the learning
    /// refuses, or an invalid `eval`.
    pub fn learn_choosing_fine_resolution(
        demos: &[crate::Demonstration],
        config: &SkillConfig,
        eval: &EvalConfig,
        candidates: &[usize],
        choose_fine_within: bool,
    ) -> Result<Skill, Error> {
        let mut trials = Vec::with_capacity(candidates.len());
        // The first candidate (the default P) and the best of the others, with their successes.
        let mut first: Option<(usize, Skill)> = None;
        let mut best: Option<(usize, Skill)> = None;
        for &positions in candidates {
            let candidate =
                SkillConfig { fine: VicinityConfig { positions, ..config.fine }, ..config.clone() };
            let mut skill = Skill::learn_until(demos, &candidate, |_, _| {}, eval.stop)?;
            if choose_fine_within {
                skill.choose_fine_within(eval)?;
            }
            let reports = evaluate(&skill, eval)?;
            let successes = reports.iter().map(|r| r.successes).sum();
            trials.push(FineResolutionTrial {
                positions,
                fine_within: skill.config().fine_within,
                successes,
                rollouts: reports.iter().map(|r| r.starts).sum(),
            });
            if first.is_none() {
                first = Some((successes, skill));
            } else if best.as_ref().is_none_or(|(s, _)| successes > *s) {
                // Strictly more successes replace the best: ties keep the earlier, smaller P.
                best = Some((successes, skill));
            }
        }
        let rollouts = trials.first().map_or(0, |t| t.rollouts);
        let (_, mut skill) = match (first, best) {
            // Another P must beat the first significantly, as for `fine_within`.
            (Some(first), Some(best))
                if !crate::fine_switch::beats((best.0, rollouts), (first.0, rollouts)) =>
            {
                first
            }
            (Some(_), Some(best)) | (Some(best), None) => best,
            (None, _) => {
                return Err(Error::OutOfRange {
                    parameter: "fine positions candidates",
                    value: "none".to_owned(),
                    expected: "at least one".to_owned(),
                });
            }
        };
        skill.fine_resolution = Some(FineResolutionChoice {
            chosen: skill.config().fine.positions,
            starts: eval.starts,
            seed: eval.seed,
            trials,
        });
        Ok(skill)
    }

    /// How the fine network's resolution was chosen, when it was chosen from the data.
    pub fn fine_resolution(&self) -> Option<&FineResolutionChoice> {
        self.fine_resolution.as_ref()
    }
}
