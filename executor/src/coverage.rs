//! What share of the configurations a run visits the skills' networks saw in their
//! demonstrations (issue 26): the measure of how much of a task the networks carry themselves,
//! and how much the neighbour rule fills in.
//!
//! A configuration is the parent assignment (effect, relation bins, high-level states) of the
//! network Δ selects ([`skills::Skill::visit`]); it was seen when every child's CPD has data for
//! it. Every inference counts, those that stalled on an unseen relation too.

use std::collections::{BTreeMap, HashSet};
use std::fmt;

use serde::{Deserialize, Serialize};

/// One skill's coverage over a run (or, summed, over an experiment's runs).
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct SkillCoverage {
    /// The skill's name.
    pub skill: String,
    /// Inferences made (control cycles that asked the skill), stalls on an unseen relation
    /// included.
    pub inferences: usize,
    /// Of those, inferences whose configuration the demonstrations visited.
    pub seen_inferences: usize,
    /// Distinct configurations visited in the run (summed over runs in an experiment).
    pub configurations: usize,
    /// Of those, configurations the demonstrations visited.
    pub seen_configurations: usize,
}

impl SkillCoverage {
    /// `seen_inferences / inferences` (1 when nothing was inferred).
    pub fn inference_share(&self) -> f64 {
        share(self.seen_inferences, self.inferences)
    }

    /// `seen_configurations / configurations` (1 when nothing was visited).
    pub fn configuration_share(&self) -> f64 {
        share(self.seen_configurations, self.configurations)
    }

    /// Per skill, the sums over `runs` (skills by name).
    pub fn summed<'a>(runs: impl IntoIterator<Item = &'a [SkillCoverage]>) -> Vec<SkillCoverage> {
        let mut sums: BTreeMap<&str, SkillCoverage> = BTreeMap::new();
        for run in runs {
            for c in run {
                let sum = sums
                    .entry(&c.skill)
                    .or_insert_with(|| SkillCoverage { skill: c.skill.clone(), ..Self::default() });
                sum.inferences += c.inferences;
                sum.seen_inferences += c.seen_inferences;
                sum.configurations += c.configurations;
                sum.seen_configurations += c.seen_configurations;
            }
        }
        sums.into_values().collect()
    }
}

impl fmt::Display for SkillCoverage {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}: {:.1}% of {} inferences, {:.1}% of {} configurations seen in the demonstrations",
            self.skill,
            100.0 * self.inference_share(),
            self.inferences,
            100.0 * self.configuration_share(),
            self.configurations
        )
    }
}

fn share(part: usize, whole: usize) -> f64 {
    if whole == 0 { 1.0 } else { part as f64 / whole as f64 }
}

/// The visits of one run, per skill.
#[derive(Debug, Default)]
pub(crate) struct CoverageTally {
    skills: BTreeMap<String, (usize, usize, HashSet<skills::skill::Visit>)>,
}

impl CoverageTally {
    /// Counts one inference of `skill` that visited `visit`.
    pub fn count(&mut self, skill: &str, visit: skills::skill::Visit) {
        if !self.skills.contains_key(skill) {
            self.skills.insert(skill.to_owned(), Default::default());
        }
        if let Some((inferences, seen, visited)) = self.skills.get_mut(skill) {
            *inferences += 1;
            *seen += usize::from(visit.seen);
            visited.insert(visit);
        }
    }

    /// The run's coverage, skills by name.
    pub fn report(&self) -> Vec<SkillCoverage> {
        self.skills
            .iter()
            .map(|(skill, (inferences, seen, visited))| SkillCoverage {
                skill: skill.clone(),
                inferences: *inferences,
                seen_inferences: *seen,
                configurations: visited.len(),
                seen_configurations: visited.iter().filter(|v| v.seen).count(),
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn visit(configuration: u64, seen: bool) -> skills::skill::Visit {
        skills::skill::Visit { network: skills::network::NetworkKind::Coarse, configuration, seen }
    }

    #[test]
    fn a_tally_counts_inferences_and_distinct_configurations_and_sums_over_runs() {
        let mut tally = CoverageTally::default();
        for (c, seen) in [(1, true), (1, true), (2, false), (3, true)] {
            tally.count("grasp", visit(c, seen));
        }
        tally.count("press", visit(9, false));
        let run = tally.report();
        assert_eq!(
            run[0],
            SkillCoverage {
                skill: "grasp".into(),
                inferences: 4,
                seen_inferences: 3,
                configurations: 3,
                seen_configurations: 2
            }
        );
        assert_eq!(run[1].configuration_share(), 0.0);
        let summed = SkillCoverage::summed([&run[..], &run[..1]]);
        assert_eq!((summed[0].inferences, summed[0].seen_configurations), (8, 4));
        assert_eq!(summed[1].inferences, 1);
    }
}
