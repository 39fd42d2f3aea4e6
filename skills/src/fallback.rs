//! How a skill answers a relation configuration: the three rules of the ablation of issues 11
//! and 26.
//!
//! The paper (section 3.3, "nearest neighbors") infers every movement from the mean over the
//! current relation bin and its N neighbours on each side of each relation dimension, N = 1 in
//! its worked example. The default here answers a configuration from its own counts when the
//! demonstrations visited it and pools its neighbours (up to `SkillConfig::neighbours`, with a
//! margin rule) only when they did not. `None` answers only visited configurations.

use serde::{Deserialize, Serialize};

/// Which neighbour rule answers a relation configuration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Fallback {
    /// The configuration's own counts when it has data; else the counts pooled over the
    /// relation bins within ±r, r = 1..=`neighbours`, at the first radius where the best is
    /// clearly best (`clear_margin`), or at the last.
    #[default]
    Default,
    /// The paper's rule: always the argmax of the mean of the CPD rows over the 3×3×3 relation
    /// bins around the current one (±1 bin in distance, orientation and inclination; the
    /// orientation wraps, the others stop at their ends), rows without data left out; nothing
    /// wider.
    Paper,
    /// Only configurations the demonstrations visited answer.
    None,
}

impl std::fmt::Display for Fallback {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Fallback::Default => "default",
            Fallback::Paper => "paper",
            Fallback::None => "none",
        })
    }
}
