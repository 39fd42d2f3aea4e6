//! The anytime mode, as LAMA runs after its first plan: restarting weighted A* with h_FF over the
//! real costs and weights [`WEIGHTS`], each search pruning every path at least as dear as the
//! best plan so far, so each plan it finds is cheaper. The last weight repeats while it keeps
//! improving; a search that runs out of states under the bound proves the best plan optimal
//! (pruning is by g only, so nothing cheaper was cut off). Every better plan is reported as it
//! is found; the time and memory bounds end the mode, keeping the best plan.

use std::time::Instant;

use super::improve::eliminate_actions;
use super::{CostType, SearchAlgorithm, SearchConfig, eager};
use crate::heuristic::HeuristicKind;
use crate::limits::Limits;
use crate::plan::{Outcome, Plan, SearchResult};
use crate::task::{OpId, Task};

/// The weights of the successive searches (LAMA 2011's after its greedy first search).
pub(crate) const WEIGHTS: [u64; 4] = [5, 3, 2, 1];

/// Improves the plan of `first` (a solved result) until the weights are done, a search proves
/// the best plan optimal, or a limit is hit; `report` sees each cheaper plan.
pub(crate) fn improve(
    task: &Task,
    first: SearchResult,
    limits: &Limits,
    start: Instant,
    report: &mut dyn FnMut(&Plan),
) -> SearchResult {
    let SearchResult { outcome: Outcome::Solved(mut best), mut stats } = first else {
        return first;
    };
    let mut step = 0;
    loop {
        let weight = WEIGHTS[step.min(WEIGHTS.len() - 1)];
        let config = SearchConfig {
            algorithm: SearchAlgorithm::Astar,
            heuristic: HeuristicKind::Ff,
            preferred_operators: false,
            bound: Some(best.cost),
            anytime: false,
            cost_type: CostType::Normal,
        };
        let result = eager::run(task, &config, limits, start, true, weight);
        let s = &result.stats;
        stats.expanded += s.expanded;
        stats.generated += s.generated;
        stats.evaluated += s.evaluated;
        stats.reopened += s.reopened;
        stats.dead_ends += s.dead_ends;
        stats.registered = stats.registered.max(s.registered);
        stats.peak_memory_bytes = stats.peak_memory_bytes.max(s.peak_memory_bytes);
        match result.outcome {
            Outcome::Solved(plan) if plan.cost < best.cost => {
                let ops: Vec<OpId> = plan.steps.iter().map(|s| s.op).collect();
                best = Plan::from_ops(task, &eliminate_actions(task, ops));
                report(&best);
            }
            // Exhausted under the bound with weight 1: nothing cheaper exists.
            Outcome::Unsolvable | Outcome::Incomplete if weight == 1 => break,
            // A plan as dear as the bound cannot come back (the bound prunes it); stop safely.
            Outcome::Solved(_) | Outcome::OutOfTime | Outcome::OutOfMemory => break,
            Outcome::Unsolvable | Outcome::Incomplete => {}
        }
        step += 1;
    }
    SearchResult { outcome: Outcome::Solved(best), stats }
}
