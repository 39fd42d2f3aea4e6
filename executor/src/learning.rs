//! What a user may change of how a skill is learned, one way for both doors: a binding in
//! `skills.yaml` and `planner learn --demos`. Each value has one parser (`FromStr`, which the
//! YAML reader calls too) and every default is the skills library's own
//! (`skills::SkillConfig::default()`): an override left out keeps it.
//!
//! ```
//! use executor::{learning::{FinePositions, FineWithin, LearningOverrides}};
//!
//! assert_eq!("auto".parse::<FineWithin>(), Ok(FineWithin::Auto));
//! assert_eq!("0.12".parse::<FineWithin>(), Ok(FineWithin::Metres(0.12)));
//! assert!("-1".parse::<FineWithin>().is_err());
//! assert_eq!("11".parse::<FinePositions>(), Ok(FinePositions::Count(11)));
//! let overrides = LearningOverrides { fine_within: Some(FineWithin::Auto), ..Default::default() };
//! let config = overrides.apply(skills::SkillConfig::builder("target")).build()?;
//! // Chosen by evaluation after learning: learned with the default until then.
//! assert_eq!(config.fine_within, skills::SkillConfig::default().fine_within);
//! assert!(overrides.choices().fine_within);
//! # Ok::<(), skills::Error>(())
//! ```

use std::fmt;
use std::str::FromStr;

use skills::{
    config::SkillConfigBuilder,
    structure::{Score, Structure},
};

use crate::skill_store::DataChoices;

/// Why a learning value does not parse: the message says what is allowed and what was given.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct OverrideError(String);

/// `fine_within`: the distance to the reference object within which the fine network
/// answers, or `auto`, chosen by evaluating candidates after learning
/// (`skills::Skill::choose_fine_within`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FineWithin {
    /// This many metres (finite, > 0).
    Metres(f64),
    /// Chosen by evaluation.
    Auto,
}

impl FineWithin {
    /// A distance, checked.
    pub fn metres(value: f64) -> Result<Self, OverrideError> {
        if value.is_finite() && value > 0.0 {
            Ok(Self::Metres(value))
        } else {
            Err(OverrideError(format!("must be a distance > 0 or `auto`, got {value}")))
        }
    }
}

impl FromStr for FineWithin {
    type Err = OverrideError;

    fn from_str(text: &str) -> Result<Self, Self::Err> {
        if text == "auto" {
            return Ok(Self::Auto);
        }
        match text.parse::<f64>() {
            Ok(value) => Self::metres(value),
            Err(_) => Err(OverrideError(format!("must be a distance > 0 or `auto`, got `{text}`"))),
        }
    }
}

impl fmt::Display for FineWithin {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Metres(m) => write!(f, "{m}"),
            Self::Auto => f.write_str("auto"),
        }
    }
}

/// The fine network's relation positions a side, or `auto`: chosen by learning and evaluating
/// the skill with each of `skills::fine_resolution::FINE_POSITIONS_CANDIDATES`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FinePositions {
    /// This many (3 to 25).
    Count(usize),
    /// Chosen by evaluation.
    Auto,
}

impl FinePositions {
    /// The fewest and most positions a side a user may give.
    pub const RANGE: std::ops::RangeInclusive<usize> = 3..=25;

    /// A count, checked.
    pub fn count(value: usize) -> Result<Self, OverrideError> {
        if Self::RANGE.contains(&value) {
            Ok(Self::Count(value))
        } else {
            Err(Self::expected(value))
        }
    }

    fn expected(given: impl fmt::Display) -> OverrideError {
        let (low, high) = (Self::RANGE.start(), Self::RANGE.end());
        OverrideError(format!("needs {low} to {high} positions or `auto`, got {given}"))
    }
}

impl FromStr for FinePositions {
    type Err = OverrideError;

    fn from_str(text: &str) -> Result<Self, Self::Err> {
        if text == "auto" {
            return Ok(Self::Auto);
        }
        match text.parse::<usize>() {
            Ok(value) => Self::count(value),
            Err(_) => Err(Self::expected(format_args!("`{text}`"))),
        }
    }
}

impl fmt::Display for FinePositions {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Count(n) => write!(f, "{n}"),
            Self::Auto => f.write_str("auto"),
        }
    }
}

/// Everything a user may change of how a skill is learned; `None` keeps the skills library's
/// default. `skills.yaml` gives `fine_within`, `fine` and `waypoints`; `planner learn --demos`
/// every one.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct LearningOverrides {
    /// The distance under which the fine network answers, or `auto`.
    pub fine_within: Option<FineWithin>,
    /// The fine network's relation positions a side, or `auto`.
    pub fine_positions: Option<FinePositions>,
    /// The side of the fine network's vicinity, metres.
    pub fine_side: Option<f64>,
    /// The coarse network's relation positions a side.
    pub coarse_positions: Option<usize>,
    /// The side of the coarse network's vicinity, metres.
    pub coarse_side: Option<f64>,
    /// Waypoints per demonstration.
    pub waypoints: Option<usize>,
    /// Fixed or learned network structure.
    pub structure: Option<Structure>,
    /// The score of structure learning.
    pub score: Option<Score>,
    /// Movement length bins over one grid spacing.
    pub move_distance_bins: Option<usize>,
    /// The largest neighbour-fallback radius, in relation bins.
    pub neighbours: Option<u16>,
    /// The Dirichlet pseudo-count per CPD cell.
    pub prior: Option<f64>,
    /// Whether inferred moves stop at the demonstrated end relation.
    pub clamp_to_end: Option<bool>,
    /// Extra counts of the demonstrated move at each waypoint.
    pub demo_move_weight: Option<u32>,
}

impl LearningOverrides {
    /// `builder` with these overrides; what is left out, or left to the data (`auto`), keeps
    /// the builder's value (the library's default) until evaluation chooses it.
    pub fn apply(&self, mut builder: SkillConfigBuilder) -> SkillConfigBuilder {
        let default = skills::SkillConfig::default();
        if let Some(FineWithin::Metres(metres)) = self.fine_within {
            builder = builder.fine_within(metres);
        }
        let fine_positions = match self.fine_positions {
            Some(FinePositions::Count(n)) => Some(n),
            _ => None,
        };
        if fine_positions.is_some() || self.fine_side.is_some() {
            builder = builder.fine(
                fine_positions.unwrap_or(default.fine.positions),
                self.fine_side.unwrap_or(default.fine.side),
            );
        }
        if self.coarse_positions.is_some() || self.coarse_side.is_some() {
            builder = builder.coarse(
                self.coarse_positions.unwrap_or(default.coarse.positions),
                self.coarse_side.unwrap_or(default.coarse.side),
            );
        }
        if let Some(count) = self.waypoints {
            builder = builder.waypoints(count);
        }
        if let Some(structure) = self.structure {
            builder = builder.structure(structure);
        }
        if let Some(score) = self.score {
            builder = builder.score(score);
        }
        if let Some(bins) = self.move_distance_bins {
            builder = builder.move_distance_bins(bins);
        }
        if let Some(radius) = self.neighbours {
            builder = builder.neighbours(radius);
        }
        if let Some(alpha) = self.prior {
            builder = builder.prior(alpha);
        }
        if let Some(clamp) = self.clamp_to_end {
            builder = builder.clamp_to_end(clamp);
        }
        if let Some(weight) = self.demo_move_weight {
            builder = builder.demo_move_weight(weight);
        }
        builder
    }

    /// Checks the overrides by the skills library's own bounds (the ones `planner learn --demos`
    /// meets when it learns), so that `skills.yaml` refuses a bad value at its line, before any
    /// demonstration is read.
    pub fn check(&self) -> Result<(), OverrideError> {
        match self.apply(skills::SkillConfig::builder("reference")).build() {
            Ok(_) => Ok(()),
            Err(skills::Error::Config { reason }) => Err(OverrideError(reason)),
            Err(other) => Err(OverrideError(other.to_string())),
        }
    }

    /// What these overrides leave to the data, chosen by evaluation when the skill is learned.
    pub fn choices(&self) -> DataChoices {
        DataChoices {
            fine_within: self.fine_within == Some(FineWithin::Auto),
            fine_resolution: self.fine_positions == Some(FinePositions::Auto),
        }
    }
}
