//! Breadth-first search: the shortest plan in steps, whatever the costs; the baseline the other
//! searches are tested against. Goal test on generation.

use std::collections::VecDeque;
use std::time::Instant;

use super::space::Space;
use super::{SearchConfig, limit_outcome};
use crate::heuristic::{CostAdjust, Evaluator, HeuristicKind};
use crate::limits::Limits;
use crate::plan::{SearchOutcome, SearchResult};
use crate::task::Task;

pub(crate) fn run(
    task: &Task,
    config: &SearchConfig,
    limits: &Limits,
    start: Instant,
) -> SearchResult {
    let mut space = Space::new(task, limits, start);
    let mut queue: VecDeque<u32> = VecDeque::new();
    let used = |queue: &VecDeque<u32>| (queue.capacity() * 4) as u64;

    let root = Space::ROOT;
    let init = task.initial_state().words();
    if task.goal.holds_in(init) {
        let outcome = space.solved(task, root);
        return space.finish(outcome, 0);
    }
    // A cheap proof for relaxed-unreachable goals, so an unsolvable task need not be exhausted.
    if Evaluator::new(task, HeuristicKind::Max, CostAdjust::Real).evaluate(init, None).is_none() {
        return space.finish(SearchOutcome::Unsolvable, 0);
    }
    queue.push_back(root);
    while let Some(id) = queue.pop_front() {
        if let Some(hit) = space.check(|| used(&queue)) {
            let b = used(&queue);
            return space.finish(limit_outcome(hit), b);
        }
        space.stats.expanded += 1;
        let g = space.nodes.g[id as usize];
        space.expand(task, id);
        for i in 0..space.applicable.len() {
            let op = space.applicable[i];
            let Some((sid, is_new, new_g)) = space.generate(task, op, g, config.bound) else {
                continue;
            };
            if !is_new {
                continue;
            }
            space.nodes.push(id, op.0, new_g);
            if task.goal.holds_in(&space.buf) {
                let b = used(&queue);
                let outcome = space.solved(task, sid);
                return space.finish(outcome, b);
            }
            queue.push_back(sid);
        }
    }
    let b = used(&queue);
    let outcome = space.exhausted();
    space.finish(outcome, b)
}
