//! Heuristics over the delete relaxation: h_FF (with preferred operators), h_add, h_max and
//! LM-cut, all with action costs. h_max and LM-cut are admissible (A* with them is cost-optimal);
//! h_FF and h_add guide the satisficing search.

mod additive;
mod cut_store;
pub(crate) mod landmark_count;
mod lmcut;
mod queue;
pub(crate) mod relaxed;

use std::fmt;
use std::str::FromStr;

use additive::{Combine, Exploration, FfState, INF};
use lmcut::LmCutState;
use relaxed::RelaxedTask;

use crate::task::{OpId, Task};

/// Which heuristic guides a search.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum HeuristicKind {
    /// h_FF: the cost of a relaxed plan (Hoffmann & Nebel 2001), with preferred operators.
    Ff,
    /// h_add: the sum of the goals' relaxed costs (not admissible).
    Add,
    /// h_max: the largest of the goals' relaxed costs (admissible).
    Max,
    /// LM-cut: a landmark cost partitioning (admissible, much better informed than h_max).
    LmCut,
    /// 0 for every state (uniform-cost search under A*).
    Blind,
}

impl HeuristicKind {
    /// Whether A* with this heuristic finds cost-optimal plans.
    pub fn is_admissible(self) -> bool {
        matches!(self, HeuristicKind::Max | HeuristicKind::LmCut | HeuristicKind::Blind)
    }

    /// The flag name: `ff`, `add`, `hmax`, `lmcut`, `blind`.
    pub fn name(self) -> &'static str {
        match self {
            HeuristicKind::Ff => "ff",
            HeuristicKind::Add => "add",
            HeuristicKind::Max => "hmax",
            HeuristicKind::LmCut => "lmcut",
            HeuristicKind::Blind => "blind",
        }
    }
}

impl fmt::Display for HeuristicKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for HeuristicKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.to_ascii_lowercase().as_str() {
            "ff" | "hff" => Ok(HeuristicKind::Ff),
            "add" | "hadd" => Ok(HeuristicKind::Add),
            "max" | "hmax" => Ok(HeuristicKind::Max),
            "lmcut" | "lm-cut" => Ok(HeuristicKind::LmCut),
            "blind" => Ok(HeuristicKind::Blind),
            other => Err(format!(
                "unknown heuristic `{other}`: expected one of ff, add, hmax, lmcut, blind"
            )),
        }
    }
}

/// How action costs enter a heuristic.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum CostAdjust {
    /// The real costs (needed for admissibility).
    Real,
    /// Real cost plus one, as LAMA does: zero-cost actions still count, and short plans win ties.
    PlusOne,
    /// One per action, whatever its cost (lama-first's `cost_type=one`).
    One,
}

impl CostAdjust {
    /// The cost a heuristic counts for an action of cost `c`.
    pub(crate) fn apply(self, c: u64) -> u64 {
        match self {
            CostAdjust::Real => c,
            CostAdjust::PlusOne => c.saturating_add(1),
            CostAdjust::One => 1,
        }
    }

    /// What the greedy searches count under `cost_type`: on unit-cost tasks the real costs
    /// whatever was asked (one per action either way).
    pub(crate) fn satisficing(task: &Task, cost_type: crate::search::CostType) -> Self {
        use crate::search::CostType;
        match cost_type {
            _ if task.is_unit_cost() => CostAdjust::Real,
            CostType::Normal => CostAdjust::Real,
            CostType::One => CostAdjust::One,
            CostType::PlusOne => CostAdjust::PlusOne,
        }
    }
}

/// A heuristic bound to a task, with its buffers.
#[derive(Debug)]
pub(crate) struct Evaluator {
    rt: RelaxedTask,
    costs: Vec<u64>,
    kind: Imp,
}

#[derive(Debug)]
enum Imp {
    Ff(FfState),
    Explore(Exploration, Combine),
    // Boxed: its buffers make it twice the size of the others.
    LmCut(Box<LmCutState>),
    Blind,
}

impl Evaluator {
    pub(crate) fn new(task: &Task, kind: HeuristicKind, adjust: CostAdjust) -> Self {
        let rt = RelaxedTask::new(task);
        let costs: Vec<u64> = rt.action_cost.iter().map(|&c| adjust.apply(c)).collect();
        let imp = match kind {
            HeuristicKind::Ff => Imp::Ff(FfState::new(&rt)),
            HeuristicKind::Add => Imp::Explore(Exploration::new(&rt), Combine::Sum),
            HeuristicKind::Max => Imp::Explore(Exploration::new(&rt), Combine::Max),
            HeuristicKind::LmCut => Imp::LmCut(Box::new(LmCutState::new(&rt))),
            HeuristicKind::Blind => Imp::Blind,
        };
        Self { rt, costs, kind: imp }
    }

    /// Lets a slow heuristic (LM-cut) cut one evaluation short at `deadline`, returning a
    /// weaker but still admissible value: the caller checks the deadline right after and stops.
    pub(crate) fn set_deadline(&mut self, deadline: crate::limits::Deadline) {
        if let Imp::LmCut(lm) = &mut self.kind {
            lm.deadline = deadline;
        }
    }

    /// Bounds what the heuristic keeps per state (LM-cut's landmarks for its successors) to
    /// `bytes`; past it, the heuristic computes again what it would have kept.
    pub(crate) fn set_store_budget(&mut self, bytes: u64) {
        if let Imp::LmCut(lm) = &mut self.kind {
            lm.store_budget = bytes;
        }
    }

    /// Whether this heuristic computes preferred operators.
    pub(crate) fn has_preferred(&self) -> bool {
        matches!(self.kind, Imp::Ff(_))
    }

    /// The estimate for the packed state `words`, `None` for a proven dead end. When asked and
    /// supported, `preferred` gets the preferred operators (sorted).
    pub(crate) fn evaluate(
        &mut self,
        words: &[u64],
        preferred: Option<&mut Vec<OpId>>,
    ) -> Option<u64> {
        match &mut self.kind {
            Imp::Ff(ff) => ff.evaluate(&self.rt, words, &self.costs, preferred),
            Imp::Explore(ex, combine) => {
                let h = ex.run(&self.rt, words, &self.costs, *combine);
                (h != INF).then_some(h)
            }
            Imp::LmCut(lm) => {
                // LM-cut uses the real costs it was built with; `costs` is only for the others.
                lm.evaluate(&self.rt, words)
            }
            Imp::Blind => Some(0),
        }
    }

    /// Makes state `id` (packed `words`) the parent of the next [`Self::evaluate_state`]
    /// calls. LM-cut loads the landmarks it found there (incremental LM-cut); the others keep
    /// nothing.
    pub(crate) fn set_parent(&mut self, id: u32, words: &[u64]) {
        if let Imp::LmCut(lm) = &mut self.kind {
            lm.set_parent(&self.rt, id, words);
        }
    }

    /// The estimate for state `id` (packed `words`), reached by `via` from the state of the
    /// last [`Self::set_parent`] (`None`: the initial state); as [`Self::evaluate`], except that
    /// LM-cut starts from the parent's landmarks and keeps this state's.
    pub(crate) fn evaluate_state(
        &mut self,
        id: u32,
        words: &[u64],
        via: Option<OpId>,
        preferred: Option<&mut Vec<OpId>>,
    ) -> Option<u64> {
        match &mut self.kind {
            Imp::LmCut(lm) => lm.evaluate_state(&self.rt, id, words, via.map(|o| o.0)),
            _ => self.evaluate(words, preferred),
        }
    }

    /// Whether [`Self::successor_bound`] gives bounds (LM-cut).
    pub(crate) fn bounds_successors(&self) -> bool {
        matches!(self.kind, Imp::LmCut(_))
    }

    /// A lower bound on the value of the successor of the last [`Self::set_parent`] by `via`,
    /// without evaluating it: LM-cut's inherited landmarks; `None` for other heuristics or a
    /// dead-end parent.
    pub(crate) fn successor_bound(&self, via: OpId) -> Option<u64> {
        match &self.kind {
            Imp::LmCut(lm) => lm.inherited(via.0),
            _ => None,
        }
    }

    /// Bytes the heuristic holds that grow with the search (LM-cut's stored landmarks).
    pub(crate) fn bytes(&self) -> u64 {
        match &self.kind {
            Imp::LmCut(lm) => lm.bytes(),
            _ => 0,
        }
    }
}

/// The value of heuristic `kind` in `state` of `task`, with real costs: `None` for a dead end.
/// For tests and tools; the search keeps its evaluator and buffers instead.
pub fn evaluate(task: &Task, kind: HeuristicKind, state: &crate::task::State) -> Option<u64> {
    Evaluator::new(task, kind, CostAdjust::Real).evaluate(state.words(), None)
}

/// The landmark-count heuristic's value in the initial state of `task`, with real costs: the
/// summed cheapest achiever cost of the landmarks that do not hold initially (their number under
/// unit costs). For tests and tools; the default search tracks landmarks along its paths.
pub fn initial_landmark_count(task: &Task) -> u64 {
    let mut lm = landmark_count::LandmarkCount::new(task, CostAdjust::Real, &mut || false);
    let init = task.initial_state().words();
    lm.push_root(init);
    lm.evaluate(0, init, &[], &mut Vec::new())
}
