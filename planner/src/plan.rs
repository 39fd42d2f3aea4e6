//! Plans and search outcomes, and the IPC plan format.

use std::fmt::Write as _;
use std::time::Duration;

use serde::Serialize;

use crate::ground_action::{GroundAction, write_call};
use crate::task::{OpId, Task};

/// One step of a plan: a ground operator.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct PlanStep {
    /// The operator in the task it was found in.
    #[serde(skip)]
    pub op: OpId,
    /// The action by name, which outlives the task.
    #[serde(flatten)]
    pub action: GroundAction,
}

impl PlanStep {
    /// `(name arg ...)`.
    pub fn label(&self) -> String {
        self.action.to_string()
    }
}

/// `(name arg ...)`: how a ground action is written in a plan, shared by plan steps and operators.
pub(crate) fn action_label(name: &str, args: &[String]) -> String {
    let mut out = String::new();
    // Writing to a String cannot fail.
    let _ = write_call(&mut out, name, args);
    out
}

/// A sequence of ground actions and its cost.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Plan {
    /// The steps, in order.
    pub steps: Vec<PlanStep>,
    /// The sum of the steps' costs (the number of steps under unit costs).
    pub cost: u64,
    /// Whether the task had unit costs.
    pub unit_cost: bool,
}

impl Plan {
    /// The plan of these operators of `task`; artificial goal operators are left out (they cost
    /// nothing).
    pub fn from_ops(task: &Task, ops: &[OpId]) -> Self {
        let steps = ops
            .iter()
            .filter(|&&op| !task.is_goal_operator(op))
            .map(|&op| {
                let o = task.operator(op);
                PlanStep { op, action: GroundAction { name: o.name.clone(), args: o.args.clone() } }
            })
            .collect();
        let cost = ops.iter().map(|&op| task.operator(op).cost).sum();
        Self { steps, cost, unit_cost: task.is_unit_cost() }
    }

    /// Number of steps.
    pub fn len(&self) -> usize {
        self.steps.len()
    }

    /// Whether the plan has no step (the goal holds initially).
    pub fn is_empty(&self) -> bool {
        self.steps.is_empty()
    }

    /// The plan in IPC format, as Fast Downward writes it: one `(action arg ...)` per line, then
    /// `; cost = N (unit cost)` or `; cost = N (general cost)`.
    pub fn to_ipc(&self) -> String {
        let mut out = String::new();
        for s in &self.steps {
            out.push_str(&s.label());
            out.push('\n');
        }
        let kind = if self.unit_cost { "unit cost" } else { "general cost" };
        let _ = writeln!(out, "; cost = {} ({kind})", self.cost);
        out
    }
}

/// How a search ended.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum SearchOutcome {
    /// A plan was found.
    Solved(Plan),
    /// The task has no plan: the reachable state space was exhausted, or the goal is not even
    /// reachable in the delete relaxation.
    Unsolvable,
    /// The search ended without a plan and without a proof (a cost bound cut it short).
    Incomplete,
    /// The timeout was hit.
    OutOfTime,
    /// The memory bound was hit.
    OutOfMemory,
}

impl SearchOutcome {
    /// The plan, if solved.
    pub fn plan(&self) -> Option<&Plan> {
        match self {
            SearchOutcome::Solved(p) => Some(p),
            _ => None,
        }
    }

    /// A short name: `solved`, `unsolvable`, `incomplete`, `out-of-time`, `out-of-memory`.
    pub fn name(&self) -> &'static str {
        match self {
            SearchOutcome::Solved(_) => "solved",
            SearchOutcome::Unsolvable => "unsolvable",
            SearchOutcome::Incomplete => "incomplete",
            SearchOutcome::OutOfTime => "out-of-time",
            SearchOutcome::OutOfMemory => "out-of-memory",
        }
    }
}

/// Counters of one search.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize)]
pub struct SearchStats {
    /// States expanded (successors generated).
    pub expanded: u64,
    /// Successor states (or, in lazy search, open-list entries) generated.
    pub generated: u64,
    /// Heuristic evaluations.
    pub evaluated: u64,
    /// States found cheaper again after being expanded, and expanded again.
    pub reopened: u64,
    /// States the heuristic recognised as dead ends.
    pub dead_ends: u64,
    /// Applicable operators left out because they lead to a successor symmetric to a kept one's
    /// (interchangeable objects).
    pub symmetric_pruned: u64,
    /// Distinct states stored.
    pub registered: u64,
    /// The cost of the first plan found, before plan improvement (`None`: no improvement phase).
    pub first_plan_cost: Option<u64>,
    /// The heuristic value of the initial state (`None`: a dead end, or no heuristic).
    pub initial_h: Option<u64>,
    /// Wall-clock time of the search.
    #[serde(skip)]
    pub search_time: Duration,
    /// The search's estimated peak memory use, in bytes.
    pub peak_memory_bytes: u64,
}

/// A search's outcome with its statistics.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SearchResult {
    /// How it ended.
    pub outcome: SearchOutcome,
    /// Its counters.
    pub stats: SearchStats,
}
