//! The landmark graph: landmarks (facts, or disjunctions of facts, that every plan makes true at
//! some point) and the greedy-necessary orderings between them (`a -> b`: `a` must hold in the
//! state right before `b` first becomes true).
//!
//! Facts are relaxed facts of [`RelaxedTask`], so a landmark may be a complement ("not p") of a
//! task fact. Landmarks are numbered in the order extraction found them, so everything that
//! iterates over them is deterministic.

use std::collections::BTreeMap;

use crate::heuristic::relaxed::RelaxedTask;
use crate::task::{FactId, GroundAtom, Task};

/// The landmarks of a task and their orderings.
#[derive(Debug, Clone, Default)]
pub(crate) struct LandmarkGraph {
    /// Per landmark: its relaxed facts, sorted (one for a fact landmark, more for a disjunction).
    pub(crate) facts: Vec<Vec<u32>>,
    /// Per landmark: whether it is a goal fact.
    pub(crate) is_goal: Vec<bool>,
    /// Per landmark: the landmarks ordered greedy-necessarily before it.
    pub(crate) parents: Vec<Vec<u32>>,
    /// Per landmark: the landmarks it is ordered greedy-necessarily before.
    pub(crate) children: Vec<Vec<u32>>,
    /// Each landmark's id by its facts.
    index: BTreeMap<Vec<u32>, u32>,
}

impl LandmarkGraph {
    /// Number of landmarks.
    pub(crate) fn len(&self) -> usize {
        self.facts.len()
    }

    /// Adds the landmark `facts` (sorted) and returns its id, or the id it already has.
    pub(crate) fn add(&mut self, facts: Vec<u32>, is_goal: bool) -> (u32, bool) {
        if let Some(&i) = self.index.get(&facts) {
            self.is_goal[i as usize] |= is_goal;
            return (i, false);
        }
        self.index.insert(facts.clone(), self.facts.len() as u32);
        self.facts.push(facts);
        self.is_goal.push(is_goal);
        self.parents.push(Vec::new());
        self.children.push(Vec::new());
        ((self.facts.len() - 1) as u32, true)
    }

    /// The id of the fact landmark `f`, if it is one.
    pub(crate) fn fact_landmark(&self, f: u32) -> Option<u32> {
        self.index.get(&[f][..]).copied()
    }

    /// Orders `before` greedy-necessarily before `after` (once).
    pub(crate) fn order(&mut self, before: u32, after: u32) {
        if before == after || self.parents[after as usize].contains(&before) {
            return;
        }
        self.parents[after as usize].push(before);
        self.children[before as usize].push(after);
    }

    /// Whether landmark `l` holds in the packed task state `words`.
    #[inline]
    pub(crate) fn holds(&self, rt: &RelaxedTask, words: &[u64], l: usize) -> bool {
        self.facts[l].iter().any(|&f| rt.holds(words, f))
    }

    /// The graph as the public [`Landmarks`] view, in task atoms.
    pub(crate) fn to_public(&self, rt: &RelaxedTask, task: &Task) -> Landmarks {
        let fact = |f: u32| {
            let (t, negated) = rt.task_fact(f);
            LandmarkFact { atom: task.atom(FactId(t)).clone(), negated }
        };
        let landmarks = (0..self.len())
            .map(|l| Landmark {
                facts: self.facts[l].iter().map(|&f| fact(f)).collect(),
                is_goal: self.is_goal[l],
            })
            .collect();
        let orderings = (0..self.len())
            .flat_map(|l| self.parents[l].iter().map(move |&p| (p as usize, l)))
            .collect();
        Landmarks { landmarks, orderings }
    }
}

/// One fact of a landmark: a task atom, or its negation.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct LandmarkFact {
    /// The atom.
    pub atom: GroundAtom,
    /// Whether the landmark is that the atom does *not* hold (from a negative condition).
    pub negated: bool,
}

impl std::fmt::Display for LandmarkFact {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.negated { write!(f, "(not {})", self.atom) } else { write!(f, "{}", self.atom) }
    }
}

/// A landmark: a fact (or a disjunction of facts) that holds at some point of every plan.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Landmark {
    /// Its facts: one for a fact landmark, several for a disjunctive one (any of them will do).
    pub facts: Vec<LandmarkFact>,
    /// Whether it is a goal.
    pub is_goal: bool,
}

impl std::fmt::Display for Landmark {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for (i, fact) in self.facts.iter().enumerate() {
            if i > 0 {
                f.write_str(" | ")?;
            }
            write!(f, "{fact}")?;
        }
        Ok(())
    }
}

/// The landmarks of a task from its initial state, as [`crate::landmarks::landmarks`] finds them.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Landmarks {
    /// The landmarks, in the order they were found (goals first).
    pub landmarks: Vec<Landmark>,
    /// Greedy-necessary orderings `(a, b)`: landmark `a` holds right before `b` first does.
    pub orderings: Vec<(usize, usize)>,
}
