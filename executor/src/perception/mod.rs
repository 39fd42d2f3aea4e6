//! Perception: the world observation abstracted into ground facts, by rules configured per
//! predicate (see [`PerceptionConfig`]) or written in Rust (see [`Perceive`]).

mod config;
mod expression;
mod perceive;
mod rules;

use std::collections::{BTreeMap, BTreeSet};
use std::fmt;
use std::path::Path;

pub use config::{DEFAULT_SETTLE_CYCLES, MAX_SETTLE_CYCLES, PerceptionConfig, RuleConfig, Side};

pub use perceive::Perceive;

use crate::error::{Error, Result};
use crate::facts::{Fact, FactSet};
use crate::snapshot::Snapshot;

/// The objects of a problem and the predicates of its domain, typed: what perception enumerates.
#[derive(Debug, Clone, Default)]
pub struct Universe {
    /// Each object with every type it belongs to (its declared type and the ancestors).
    pub objects: BTreeMap<String, BTreeSet<String>>,
    /// Each predicate with its parameters' types (several for an `either` type).
    pub predicates: BTreeMap<String, Vec<Vec<String>>>,
}

impl Universe {
    /// Every argument tuple of `predicate` built from objects of the right types, sorted.
    fn candidates(&self, param_types: &[Vec<String>]) -> Vec<Vec<String>> {
        let mut tuples: Vec<Vec<String>> = vec![Vec::new()];
        for tys in param_types {
            let fitting: Vec<&String> = self
                .objects
                .iter()
                .filter(|(_, types)| tys.iter().any(|ty| types.contains(ty) || ty == "object"))
                .map(|(name, _)| name)
                .collect();
            tuples = tuples
                .into_iter()
                .flat_map(|t| {
                    fitting.iter().map(move |o| {
                        let mut t = t.clone();
                        t.push((*o).clone());
                        t
                    })
                })
                .collect();
        }
        tuples
    }
}

/// Assembles a [`Perception`]: built-in rules from a file, custom ones in code, static facts.
pub struct PerceptionBuilder {
    universe: Universe,
    rules: BTreeMap<String, Box<dyn Perceive>>,
    static_facts: FactSet,
    settle_cycles: u32,
}

impl fmt::Debug for PerceptionBuilder {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("PerceptionBuilder")
            .field("rules", &self.rules.keys().collect::<Vec<_>>())
            .field("static_facts", &self.static_facts.len())
            .finish()
    }
}

impl PerceptionBuilder {
    /// A builder over the problem's objects and predicates.
    pub fn new(universe: Universe) -> Self {
        Self {
            universe,
            rules: BTreeMap::new(),
            static_facts: FactSet::new(),
            settle_cycles: config::DEFAULT_SETTLE_CYCLES,
        }
    }

    /// Adds every rule of a perception file, checking each predicate exists with the rule's arity.
    pub fn config(mut self, config: &PerceptionConfig, path: &Path) -> Result<Self> {
        self.settle_cycles = config.settle_cycles;
        for (name, rule) in &config.predicates {
            let name = name.to_lowercase();
            let Some(params) = self.universe.predicates.get(&name) else {
                return Err(Error::config(
                    path,
                    format!("predicate `{name}` is not declared in the domain"),
                ));
            };
            if params.len() != rule.arity() {
                return Err(Error::config(
                    path,
                    format!(
                        "predicate `{name}` has {} parameter(s) but rule `{}` reads {}",
                        params.len(),
                        rule.name(),
                        rule.arity()
                    ),
                ));
            }
            let objects: Vec<String> = self.universe.objects.keys().cloned().collect();
            let built = rules::build(rule, &objects)
                .map_err(|e| Error::config(path, format!("predicate `{name}`: test, {e}")))?;
            self.rules.insert(name, built);
        }
        Ok(self)
    }

    /// Registers a custom rule for `predicate` (replacing a configured one).
    pub fn rule(mut self, predicate: impl Into<String>, rule: Box<dyn Perceive>) -> Self {
        self.rules.insert(predicate.into().to_lowercase(), rule);
        self
    }

    /// Facts that hold throughout (the problem's `:init` facts of static predicates).
    pub fn static_facts(mut self, facts: FactSet) -> Self {
        self.static_facts = facts;
        self
    }

    /// Checks that every predicate in `changing` (those some action changes) has a rule, and
    /// compiles the candidate tuples. `path` names the perception file in errors.
    pub fn build(self, changing: &BTreeSet<String>, path: &Path) -> Result<Perception> {
        if let Some(missing) = changing.iter().find(|p| !self.rules.contains_key(*p)) {
            return Err(Error::config(
                path,
                format!(
                    "predicate `{missing}` changes during the task but has no perception rule \
                     (add `{missing}: {{ rule: … }}` under `predicates:`)"
                ),
            ));
        }
        let static_facts: FactSet = self
            .static_facts
            .into_iter()
            .filter(|f| !self.rules.contains_key(&f.predicate))
            .collect();
        let mut entries = Vec::new();
        for (predicate, rule) in self.rules {
            let params = self.universe.predicates.get(&predicate).cloned().unwrap_or_default();
            let candidates = self.universe.candidates(&params);
            entries.push(Entry { predicate, candidates, rule });
        }
        Ok(Perception { entries, static_facts, settle_cycles: self.settle_cycles.max(1) })
    }
}

struct Entry {
    predicate: String,
    candidates: Vec<Vec<String>>,
    rule: Box<dyn Perceive>,
}

/// Abstracts a [`Snapshot`] into the ground facts that hold in it.
pub struct Perception {
    entries: Vec<Entry>,
    static_facts: FactSet,
    settle_cycles: u32,
}

/// The perceived facts as the control loop holds them between cycles: one bit per candidate
/// atom, and for each how many cycles in a row the world has read otherwise.
#[derive(Debug, Clone, Default)]
pub(crate) struct FactBits {
    held: Vec<bool>,
    disagreeing: Vec<u32>,
}

impl fmt::Debug for Perception {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Perception")
            .field("perceived", &self.perceived_predicates())
            .field("static_facts", &self.static_facts)
            .finish()
    }
}

impl Perception {
    /// All facts that hold: the perceived ones and the static ones.
    pub fn perceive(&self, world: &Snapshot) -> FactSet {
        let mut facts = self.static_facts.clone();
        for entry in &self.entries {
            for args in &entry.candidates {
                if entry.rule.holds(args, world) {
                    facts.insert(Fact { predicate: entry.predicate.clone(), args: args.clone() });
                }
            }
        }
        facts
    }

    /// Evaluates every candidate atom into `bits` (one per candidate, in a fixed order) and says
    /// whether any changed: the control loop rebuilds the fact set only then. A fact changes
    /// once the world has read otherwise for `settle_cycles` cycles in a row; the first
    /// evaluation (empty `bits`) takes the world as it reads.
    pub(crate) fn evaluate(&self, world: &Snapshot, bits: &mut FactBits) -> bool {
        let total: usize = self.entries.iter().map(|e| e.candidates.len()).sum();
        let first = bits.held.len() != total;
        if first {
            bits.held = vec![false; total];
            bits.disagreeing = vec![0; total];
        }
        let mut changed = first;
        let mut i = 0;
        for entry in &self.entries {
            for args in &entry.candidates {
                let holds = entry.rule.holds(args, world);
                if bits.held[i] == holds {
                    bits.disagreeing[i] = 0;
                } else {
                    bits.disagreeing[i] += 1;
                    if first || bits.disagreeing[i] >= self.settle_cycles {
                        bits.held[i] = holds;
                        bits.disagreeing[i] = 0;
                        changed = true;
                    }
                }
                i += 1;
            }
        }
        changed
    }

    /// The bits most of `readings` hold (each evaluated from empty bits, so each is the world as
    /// it read then): a fact that noise flickers in fewer than half of them is not taken.
    pub(crate) fn majority(readings: &[FactBits]) -> FactBits {
        let total = readings.first().map_or(0, |r| r.held.len());
        let held = (0..total)
            .map(|i| {
                2 * readings.iter().filter(|r| r.held.get(i) == Some(&true)).count()
                    > readings.len()
            })
            .collect();
        FactBits { held, disagreeing: vec![0; total] }
    }

    /// The fact set of evaluated `bits`, static facts included.
    pub(crate) fn facts_of(&self, bits: &FactBits) -> FactSet {
        let bits = &bits.held;
        let mut facts = self.static_facts.clone();
        let mut i = 0;
        for entry in &self.entries {
            for args in &entry.candidates {
                if bits.get(i).copied().unwrap_or(false) {
                    facts.insert(Fact { predicate: entry.predicate.clone(), args: args.clone() });
                }
                i += 1;
            }
        }
        facts
    }

    /// The predicates read from the world (the others are static).
    pub fn perceived_predicates(&self) -> BTreeSet<String> {
        self.entries.iter().map(|e| e.predicate.clone()).collect()
    }

    /// The static facts (from the problem's `:init`).
    pub fn static_facts(&self) -> &FactSet {
        &self.static_facts
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `(high)`: the end-effector above 10 cm, a threshold a noisy height crosses back and forth.
    #[derive(Debug)]
    struct High;
    impl Perceive for High {
        fn holds(&self, _: &[String], world: &Snapshot) -> bool {
            world.end_effector.z > 0.10
        }
    }

    fn perception(settle_cycles: u32) -> Perception {
        let mut universe = Universe::default();
        universe.predicates.insert("high".into(), Vec::new());
        let mut builder = PerceptionBuilder::new(universe).rule("high", Box::new(High));
        builder.settle_cycles = settle_cycles;
        builder.build(&BTreeSet::from(["high".to_owned()]), Path::new("perception.yaml")).unwrap()
    }

    /// The facts after each height, evaluated one control cycle each.
    fn facts_over(perception: &Perception, heights: &[f64]) -> Vec<bool> {
        let mut bits = FactBits::default();
        let mut world = Snapshot::empty();
        heights
            .iter()
            .map(|&z| {
                world.end_effector.z = z;
                perception.evaluate(&world, &mut bits);
                perception.facts_of(&bits).iter().any(|f| f.predicate == "high")
            })
            .collect()
    }

    #[test]
    fn settling_holds_a_fact_through_noise_at_its_threshold() {
        // Noise at the threshold, then a clear rise.
        let heights = [0.099, 0.101, 0.099, 0.101, 0.099, 0.12, 0.12, 0.12, 0.12];
        let at_once = facts_over(&perception(1), &heights);
        assert_eq!(at_once, [false, true, false, true, false, true, true, true, true]);
        let settled = facts_over(&perception(3), &heights);
        assert_eq!(settled, [false, false, false, false, false, false, false, true, true]);
    }

    #[test]
    fn the_first_evaluation_takes_the_world_as_it_reads() {
        assert_eq!(facts_over(&perception(5), &[0.2, 0.2]), [true, true]);
    }

    #[test]
    fn settle_cycles_is_bounded_and_named_with_its_line() {
        let path = Path::new("perception.yaml");
        let text =
            |n: u32| format!("predicates:\n  holding: {{ rule: holding }}\nsettle_cycles: {n}\n");
        assert_eq!(PerceptionConfig::from_yaml(&text(3), path).unwrap().settle_cycles, 3);
        for n in [0, MAX_SETTLE_CYCLES + 1] {
            let err = PerceptionConfig::from_yaml(&text(n), path).unwrap_err().to_string();
            assert!(
                err.starts_with("perception.yaml:3:") && err.contains("settle_cycles"),
                "{err}"
            );
        }
        let default = "predicates:\n  holding: { rule: holding }\n";
        assert_eq!(PerceptionConfig::from_yaml(default, path).unwrap().settle_cycles, 1);
    }
}
