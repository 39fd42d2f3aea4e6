//! Ground facts as the executor sees them (the planner's ground atoms), in sets that compare, diff
//! and print deterministically (sorted, never hash order).

use std::collections::BTreeSet;
use std::fmt;

use serde::{Deserialize, Serialize};

/// One ground atom, e.g. `(in croissant dish)`: the planner's own type, so that facts pass
/// between perception, the monitor and the planner without conversion.
pub use planner::task::GroundAtom as Fact;

/// A set of ground facts in sorted order, so that printing and JSON are deterministic.
pub type FactSet = BTreeSet<Fact>;

/// What differs between an expected and an observed fact set.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct FactDiff {
    /// Expected but not observed.
    pub missing: Vec<Fact>,
    /// Observed but not expected.
    pub unexpected: Vec<Fact>,
}

impl FactDiff {
    /// The difference `expected` vs `observed`, restricted to the predicates in `scope` when given
    /// (static predicates come from the problem and are never observed).
    pub fn between(
        expected: &FactSet,
        observed: &FactSet,
        scope: Option<&BTreeSet<String>>,
    ) -> Self {
        let in_scope = |f: &&Fact| scope.is_none_or(|s| s.contains(&f.predicate));
        Self {
            missing: expected.difference(observed).filter(in_scope).cloned().collect(),
            unexpected: observed.difference(expected).filter(in_scope).cloned().collect(),
        }
    }

    /// Whether both sides agree.
    pub fn is_empty(&self) -> bool {
        self.missing.is_empty() && self.unexpected.is_empty()
    }
}

impl fmt::Display for FactDiff {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let list = |facts: &[Fact]| facts.iter().map(Fact::to_string).collect::<Vec<_>>().join(" ");
        let mut parts = Vec::new();
        if !self.missing.is_empty() {
            parts.push(format!("expected but not observed: {}", list(&self.missing)));
        }
        if !self.unexpected.is_empty() {
            parts.push(format!("observed but not expected: {}", list(&self.unexpected)));
        }
        write!(f, "{}", parts.join("; "))
    }
}

/// Prints a fact set as `(a) (b) ...`.
pub fn format_facts<'a>(facts: impl IntoIterator<Item = &'a Fact>) -> String {
    facts.into_iter().map(Fact::to_string).collect::<Vec<_>>().join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn diff_lists_both_sides_within_scope() {
        let expected: FactSet =
            [Fact::new("in", &["c", "dish"]), Fact::new("controls", &["b", "s"])].into();
        let observed: FactSet = [Fact::new("in", &["c", "pan"])].into();
        let scope: BTreeSet<String> = ["in".to_string()].into();
        let diff = FactDiff::between(&expected, &observed, Some(&scope));
        assert_eq!(diff.missing, vec![Fact::new("in", &["c", "dish"])]);
        assert_eq!(diff.unexpected, vec![Fact::new("in", &["c", "pan"])]);
        assert_eq!(
            diff.to_string(),
            "expected but not observed: (in c dish); observed but not expected: (in c pan)"
        );
    }
}
