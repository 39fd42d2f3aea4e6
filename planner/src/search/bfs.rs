//! Breadth-first search: the shortest plan in steps, whatever the costs; the baseline the other
//! searches are tested against. Goal test on generation.

use std::collections::VecDeque;
use std::time::Instant;

use super::registry::Registry;
use super::successors::SuccessorGenerator;
use super::{Nodes, SearchConfig, exhausted, limit_outcome, solved};
use crate::heuristic::{CostAdjust, Evaluator, HeuristicKind};
use crate::limits::{LimitChecker, Limits};
use crate::plan::{Outcome, SearchResult, SearchStats};
use crate::task::{OpId, Task, apply_into, words_for};

pub(crate) fn run(
    task: &Task,
    config: &SearchConfig,
    limits: &Limits,
    start: Instant,
) -> SearchResult {
    let succ = SuccessorGenerator::new(task);
    let words = words_for(task.num_facts());
    let mut registry = Registry::new(words);
    let mut nodes = Nodes::default();
    let mut stats = SearchStats::default();
    let mut checker = LimitChecker::new(limits, start);
    let mut queue: VecDeque<u32> = VecDeque::new();
    let mut pruned = false;
    let mut applicable: Vec<OpId> = Vec::new();
    let mut buf = vec![0u64; words];
    let mut state = vec![0u64; words];
    let finish = |outcome: Outcome, mut stats: SearchStats, registry: &Registry, bytes: u64| {
        stats.registered = registry.len() as u64;
        stats.peak_memory_bytes = bytes;
        SearchResult { outcome, stats }
    };
    let used = |registry: &Registry, nodes: &Nodes, queue: &VecDeque<u32>| {
        registry.bytes() + nodes.bytes() + (queue.capacity() * 4) as u64
    };

    let init = task.initial_state().words();
    let (root, _) = registry.insert(init);
    nodes.push(Nodes::NO_PARENT, 0, 0);
    if task.goal.holds_in(init) {
        return finish(solved(task, &nodes, root), stats, &registry, 0);
    }
    // A cheap proof for relaxed-unreachable goals, so an unsolvable task need not be exhausted.
    if Evaluator::new(task, HeuristicKind::Max, CostAdjust::Real).evaluate(init, None).is_none() {
        return finish(Outcome::Unsolvable, stats, &registry, 0);
    }
    queue.push_back(root);
    while let Some(id) = queue.pop_front() {
        if let Some(hit) = checker.check(|| used(&registry, &nodes, &queue)) {
            let b = used(&registry, &nodes, &queue);
            return finish(limit_outcome(hit), stats, &registry, b);
        }
        stats.expanded += 1;
        state.copy_from_slice(registry.get(id));
        let g = nodes.g[id as usize];
        succ.applicable(task, &state, &mut applicable);
        for &op in &applicable {
            let o = &task.operators[op.index()];
            let new_g = g.saturating_add(o.cost);
            if config.bound.is_some_and(|b| new_g >= b) {
                pruned = true;
                continue;
            }
            apply_into(o, &state, &mut buf);
            stats.generated += 1;
            let (sid, is_new) = registry.insert(&buf);
            if !is_new {
                continue;
            }
            nodes.push(id, op.0, new_g);
            if task.goal.holds_in(&buf) {
                let b = used(&registry, &nodes, &queue);
                return finish(solved(task, &nodes, sid), stats, &registry, b);
            }
            queue.push_back(sid);
        }
    }
    let b = used(&registry, &nodes, &queue);
    finish(exhausted(pruned), stats, &registry, b)
}
