//! Search over the grounded task: LAMA's first search (the default: lazy greedy best-first search
//! alternating h_FF and landmark-count queues with preferred operators) followed by plan
//! improvement (action elimination and plan neighbourhood graph search) and, on request, anytime
//! rounds of neighbourhood search and weighted A*; lazy greedy best-first search with one heuristic, eager greedy
//! best-first, A* (with an admissible heuristic, cost-optimal) and breadth-first search.
//!
//! Every search stores states once, bit-packed, in a `registry::Registry`, breaks ties
//! deterministically (lower h, then first in), checks its time and memory bounds every few
//! hundred steps, and ends with an [`SearchOutcome`].

mod anytime;
mod batched;
mod bfs;
pub mod choice;
mod eager;
mod improve;
mod lama;
mod lazy;
mod registry;
mod space;
mod successors;
mod symmetry;
mod type_based;

use std::fmt;
use std::str::FromStr;
use std::time::Instant;

use crate::heuristic::HeuristicKind;
use crate::limits::{LimitHit, Limits};
use crate::plan::{Plan, SearchOutcome, SearchResult, SearchStats};
use crate::task::{OpId, Task};

/// The search algorithm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SearchAlgorithm {
    /// LAMA's first search: lazy greedy best-first search alternating between h_FF and the
    /// landmark-count heuristic, each with a preferred-operator queue boosted on progress, costs
    /// counted plus one; its first plan is then improved as with [`SearchAlgorithm::Gbfs`]. The
    /// heuristic of the [`SearchConfig`] is not used.
    Lama,
    /// Greedy best-first search, lazy (deferred) evaluation, with a preferred-operator queue
    /// boosted on progress, like Fast Downward's `lazy_greedy` in LAMA's first iteration; its
    /// first plan is then improved by action elimination and plan neighbourhood graph search
    /// within a small, deterministic budget (never a dearer plan).
    Gbfs,
    /// Greedy best-first search with eager evaluation (every successor evaluated when generated).
    EagerGbfs,
    /// A*: f = g + h, ties broken on lower h, then first in. Cost-optimal with an admissible h.
    Astar,
    /// Breadth-first search (ignores costs and heuristics): shortest plans in steps.
    Bfs,
}

impl SearchAlgorithm {
    /// The flag name.
    pub fn name(self) -> &'static str {
        match self {
            SearchAlgorithm::Lama => "lama",
            SearchAlgorithm::Gbfs => "gbfs",
            SearchAlgorithm::EagerGbfs => "eager-gbfs",
            SearchAlgorithm::Astar => "astar",
            SearchAlgorithm::Bfs => "bfs",
        }
    }
}

impl fmt::Display for SearchAlgorithm {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for SearchAlgorithm {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.to_ascii_lowercase().as_str() {
            "lama" | "lama-first" => Ok(SearchAlgorithm::Lama),
            "gbfs" | "lazy-gbfs" | "greedy" => Ok(SearchAlgorithm::Gbfs),
            "eager-gbfs" => Ok(SearchAlgorithm::EagerGbfs),
            "astar" | "a*" => Ok(SearchAlgorithm::Astar),
            "bfs" | "breadth-first" => Ok(SearchAlgorithm::Bfs),
            other => Err(format!(
                "unknown search `{other}`: expected one of lama, gbfs, eager-gbfs, astar, bfs"
            )),
        }
    }
}

/// What the greedy searches' heuristics count per action under action costs (Fast Downward's
/// `cost_type`); the plan's cost, plan improvement and `anytime` always use the real costs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum CostType {
    /// One per action, as lama-first does: a greedy search on distances finds a first plan
    /// fastest (elevators and transport instances in `bench/planners` are solved 4-40 times
    /// faster than with cost plus one), and improvement then lowers its cost.
    #[default]
    One,
    /// Real cost plus one, as LAMA 2011's first search: zero-cost actions still count.
    PlusOne,
    /// The real costs.
    Normal,
}

impl FromStr for CostType {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.to_ascii_lowercase().as_str() {
            "one" => Ok(CostType::One),
            "plusone" | "plus-one" => Ok(CostType::PlusOne),
            "normal" | "real" => Ok(CostType::Normal),
            other => Err(format!("unknown cost type `{other}`: expected one, plusone or normal")),
        }
    }
}

/// What to search with.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SearchConfig {
    /// The algorithm.
    pub algorithm: SearchAlgorithm,
    /// The heuristic (ignored by breadth-first search).
    pub heuristic: HeuristicKind,
    /// Use the heuristic's preferred operators (greedy searches with h_FF).
    pub preferred_operators: bool,
    /// Only plans cheaper than this are searched for; a search that runs out of states under the
    /// bound ends [`SearchOutcome::Incomplete`].
    pub bound: Option<u64>,
    /// After the first plan of a satisficing search ([`SearchAlgorithm::Lama`] or
    /// [`SearchAlgorithm::Gbfs`]), keep looking for cheaper plans in rounds of plan
    /// neighbourhood graph search and weighted A* (weights 5, 3, 2, 1, real costs), with
    /// budgets doubling each round, until a limit or a proof of optimality.
    pub anytime: bool,
    /// What the greedy searches ([`SearchAlgorithm::Lama`], [`SearchAlgorithm::Gbfs`]) count
    /// per action in their heuristics.
    pub cost_type: CostType,
    /// Add a type-based exploration list (Xie, Müller and Holte 2014: a random (h, g) bucket,
    /// seeded with a constant) to the alternation of [`SearchAlgorithm::Lama`]'s first search,
    /// for dead ends the heuristics cannot see; see `search/type_based.rs`.
    pub type_based: bool,
    /// A* with LM-cut (weight 1) evaluates a state when it is first taken from the open list,
    /// queued until then under the landmarks it inherits from its parent; see
    /// `search/eager.rs`. Fewer evaluations, the same optimal cost. Ignored by other searches.
    pub deferred_evaluation: bool,
}

impl SearchConfig {
    /// The default satisficing planner: LAMA's first search (h_FF and landmarks, preferred
    /// operators), then plan improvement.
    pub fn satisficing() -> Self {
        Self {
            algorithm: SearchAlgorithm::Lama,
            heuristic: HeuristicKind::Ff,
            preferred_operators: true,
            bound: None,
            anytime: false,
            cost_type: CostType::One,
            type_based: true,
            deferred_evaluation: true,
        }
    }

    /// The default optimal planner: A* with LM-cut.
    pub fn optimal() -> Self {
        Self {
            algorithm: SearchAlgorithm::Astar,
            heuristic: HeuristicKind::LmCut,
            preferred_operators: false,
            bound: None,
            anytime: false,
            cost_type: CostType::One,
            type_based: false,
            deferred_evaluation: true,
        }
    }

    /// Breadth-first search.
    pub fn breadth_first() -> Self {
        Self {
            algorithm: SearchAlgorithm::Bfs,
            heuristic: HeuristicKind::Blind,
            preferred_operators: false,
            bound: None,
            anytime: false,
            cost_type: CostType::One,
            type_based: false,
            deferred_evaluation: true,
        }
    }
}

impl Default for SearchConfig {
    fn default() -> Self {
        Self::satisficing()
    }
}

/// Searches `task` for a plan.
///
/// ```
/// use std::path::Path;
/// use planner::{limits::Limits, plan::SearchOutcome, search::SearchConfig};
///
/// let (domain, problem) = planner::load(Path::new("../domains/kitchen/heat_croissant.pddl"), None)?;
/// let (task, _) = planner::ground::ground(&domain, &problem)?;
/// let result = planner::search::search(&task, &SearchConfig::optimal(), &Limits::new());
/// let SearchOutcome::Solved(plan) = result.outcome else { panic!("the kitchen is solvable") };
/// assert_eq!(plan.cost, 7); // the paper's seven steps
/// assert_eq!(plan.steps[0].label(), "(press-on button stove4)");
/// # Ok::<(), planner::Error>(())
/// ```
pub fn search(task: &Task, config: &SearchConfig, limits: &Limits) -> SearchResult {
    search_reporting(task, config, limits, &mut |_| {})
}

/// [`search`], calling `report` with each plan as it is found: the first plan, the one plan
/// improvement makes of it when cheaper and, with [`SearchConfig::anytime`], every cheaper one
/// after it. The result holds the last (cheapest) one.
///
/// ```
/// use std::path::Path;
/// use planner::{limits::Limits, search::SearchConfig};
///
/// let (domain, problem) = planner::load(Path::new("../domains/transport/p01.pddl"), None)?;
/// let (task, _) = planner::ground::ground(&domain, &problem)?;
/// let config = SearchConfig { anytime: true, ..SearchConfig::satisficing() };
/// let mut costs = Vec::new();
/// let result = planner::search::search_reporting(&task, &config, &Limits::new(), &mut |p| costs.push(p.cost));
/// let plan = result.outcome.plan().expect("transport p01 is solvable");
/// assert_eq!(costs.last(), Some(&plan.cost));
/// assert!(costs.windows(2).all(|w| w[1] < w[0])); // each report is cheaper
/// # Ok::<(), planner::Error>(())
/// ```
pub fn search_reporting(
    task: &Task,
    config: &SearchConfig,
    limits: &Limits,
    report: &mut dyn FnMut(&Plan),
) -> SearchResult {
    let start = Instant::now();
    let mut result = if task.goal_unreachable() {
        SearchResult { outcome: SearchOutcome::Unsolvable, stats: SearchStats::default() }
    } else {
        let first = match config.algorithm {
            SearchAlgorithm::Lama => lama::run(task, config, limits, start),
            SearchAlgorithm::Gbfs => lazy::run(task, config, limits, start),
            SearchAlgorithm::EagerGbfs => eager::run(task, config, limits, start, false, 1, None),
            SearchAlgorithm::Astar => eager::run(task, config, limits, start, true, 1, None),
            SearchAlgorithm::Bfs => bfs::run(task, config, limits, start),
        };
        // The first plan is reported before improvement starts, so a caller that keeps each
        // report (the CLI writes it to -o) has it however improvement ends.
        if let Some(plan) = first.outcome.plan() {
            report(plan);
        }
        let satisficing = matches!(config.algorithm, SearchAlgorithm::Lama | SearchAlgorithm::Gbfs);
        let first = if satisficing {
            let cost = first.outcome.plan().map(|p| p.cost);
            let improved = improve_plan(task, first, limits, start);
            if let Some(plan) = improved.outcome.plan().filter(|p| Some(p.cost) < cost) {
                report(plan);
            }
            improved
        } else {
            first
        };
        if config.anytime && satisficing {
            anytime::improve(task, first, limits, start, report)
        } else {
            first
        }
    };
    result.stats.search_time = start.elapsed();
    result
}

/// The plan-improvement phase of the default search: the first plan, post-processed by action
/// elimination and plan neighbourhood graph search within a budget of generated successors that
/// grows with the first search's effort (deterministic; see [`improve`]).
fn improve_plan(task: &Task, first: SearchResult, limits: &Limits, start: Instant) -> SearchResult {
    let SearchResult { outcome: SearchOutcome::Solved(plan), mut stats } = first else {
        return first;
    };
    let ops: Vec<OpId> = plan.steps.iter().map(|s| s.op).collect();
    let budget = IMPROVE_BUDGET_BASE.saturating_add(stats.generated / IMPROVE_BUDGET_DIVISOR);
    let mut checker = crate::limits::LimitChecker::new(limits, start);
    let (ops, istats) = improve::improve(task, ops, budget, &mut checker);
    stats.first_plan_cost = Some(plan.cost);
    stats.expanded += istats.expanded;
    stats.generated += istats.generated;
    SearchResult { outcome: SearchOutcome::Solved(Plan::from_ops(task, &ops)), stats }
}

/// Plan improvement may generate this many successors, plus one per [`IMPROVE_BUDGET_DIVISOR`]
/// open-list entries of the first search: small next to the first search on large tasks (a few
/// tens of milliseconds), and enough on the benchmark's instances for mean plan costs below
/// lama-first's (`bench/planners/results.md`).
const IMPROVE_BUDGET_BASE: u64 = 30_000;
const IMPROVE_BUDGET_DIVISOR: u64 = 2;

/// Per-state search data, parallel to the registry's ids.
#[derive(Debug, Default)]
pub(crate) struct Nodes {
    pub(crate) parent: Vec<u32>,
    pub(crate) op: Vec<u32>,
    pub(crate) g: Vec<u64>,
}

impl Nodes {
    pub(crate) const NO_PARENT: u32 = u32::MAX;

    pub(crate) fn push(&mut self, parent: u32, op: u32, g: u64) {
        self.parent.push(parent);
        self.op.push(op);
        self.g.push(g);
    }

    /// The operators from the initial state to `id`.
    pub(crate) fn path(&self, mut id: u32) -> Vec<OpId> {
        let mut ops = Vec::new();
        while self.parent[id as usize] != Self::NO_PARENT {
            ops.push(OpId(self.op[id as usize]));
            id = self.parent[id as usize];
        }
        ops.reverse();
        ops
    }

    pub(crate) fn bytes(&self) -> u64 {
        (self.parent.capacity() * 4 + self.op.capacity() * 4 + self.g.capacity() * 8) as u64
    }
}

/// The outcome for a hit limit.
pub(crate) fn limit_outcome(hit: LimitHit) -> SearchOutcome {
    match hit {
        LimitHit::Time => SearchOutcome::OutOfTime,
        LimitHit::Memory => SearchOutcome::OutOfMemory,
    }
}

/// The outcome of an exhausted search: a proof, unless the bound cut some state off.
pub(crate) fn exhausted(pruned_by_bound: bool) -> SearchOutcome {
    if pruned_by_bound { SearchOutcome::Incomplete } else { SearchOutcome::Unsolvable }
}

/// The solved outcome for the path to `id`.
pub(crate) fn solved(task: &Task, nodes: &Nodes, id: u32) -> SearchOutcome {
    SearchOutcome::Solved(Plan::from_ops(task, &nodes.path(id)))
}
