//! Eager best-first search: A* (key g + h, ties on lower h, then first in) and greedy best-first
//! (key h, then first in). Successors are evaluated when generated. A* reopens a state reached
//! again more cheaply, so it stays optimal with admissible but inconsistent heuristics; the
//! greedy search never reopens.

use std::cmp::Reverse;
use std::collections::BinaryHeap;
use std::time::Instant;

use super::registry::Registry;
use super::successors::SuccessorGenerator;
use super::{Nodes, SearchConfig, exhausted, limit_outcome, solved};
use crate::heuristic::{CostAdjust, Evaluator};
use crate::limits::{LimitChecker, Limits};
use crate::plan::{Outcome, SearchResult, SearchStats};
use crate::task::{OpId, Task, apply_into, words_for};

/// (primary key, secondary key, insertion order, g at insertion, state id).
type Entry = Reverse<(u64, u64, u64, u64, u32)>;

/// h of a state not evaluated yet, or a dead end.
const UNKNOWN: u64 = u64::MAX;

pub(crate) fn run(
    task: &Task,
    config: &SearchConfig,
    limits: &Limits,
    start: Instant,
    astar: bool,
) -> SearchResult {
    let adjust = if astar || task.is_unit_cost() { CostAdjust::Real } else { CostAdjust::PlusOne };
    let mut eval = Evaluator::new(task, config.heuristic, adjust);
    let succ = SuccessorGenerator::new(task);
    let words = words_for(task.num_facts());
    let mut registry = Registry::new(words);
    let mut nodes = Nodes::default();
    let mut h_of: Vec<u64> = Vec::new();
    let mut closed: Vec<bool> = Vec::new();
    let mut stats = SearchStats::default();
    let mut checker = LimitChecker::new(limits, start);
    let mut open: BinaryHeap<Entry> = BinaryHeap::new();
    let mut seq = 0u64;
    let mut pruned = false;
    let mut applicable: Vec<OpId> = Vec::new();
    let mut buf = vec![0u64; words];
    let mut state = vec![0u64; words];

    let key = |g: u64, h: u64| if astar { (g.saturating_add(h), h) } else { (h, 0) };
    let used = |registry: &Registry, nodes: &Nodes, open: &BinaryHeap<Entry>, n: usize| {
        registry.bytes() + nodes.bytes() + (n * 9) as u64 + (open.capacity() * 40) as u64
    };
    let finish = |outcome: Outcome, mut stats: SearchStats, registry: &Registry, bytes: u64| {
        stats.registered = registry.len() as u64;
        stats.peak_memory_bytes = bytes;
        SearchResult { outcome, stats }
    };

    let init = task.initial_state().words();
    let (root, _) = registry.insert(init);
    nodes.push(Nodes::NO_PARENT, 0, 0);
    stats.evaluated += 1;
    let Some(h0) = eval.evaluate(init, None) else {
        stats.dead_ends += 1;
        return finish(Outcome::Unsolvable, stats, &registry, 0);
    };
    stats.initial_h = Some(h0);
    h_of.push(h0);
    closed.push(false);
    let (k1, k2) = key(0, h0);
    open.push(Reverse((k1, k2, seq, 0, root)));

    while let Some(Reverse((_, _, _, g, id))) = open.pop() {
        let n = closed.len();
        if let Some(hit) = checker.check(|| used(&registry, &nodes, &open, n)) {
            let b = used(&registry, &nodes, &open, n);
            return finish(limit_outcome(hit), stats, &registry, b);
        }
        let idu = id as usize;
        if g > nodes.g[idu] || (closed[idu] && !astar) {
            continue; // a stale entry
        }
        if closed[idu] {
            stats.reopened += 1;
        }
        if task.goal.holds_in(registry.get(id)) {
            let b = used(&registry, &nodes, &open, n);
            return finish(solved(task, &nodes, id), stats, &registry, b);
        }
        closed[idu] = true;
        stats.expanded += 1;
        state.copy_from_slice(registry.get(id));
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
            let su = sid as usize;
            if is_new {
                nodes.push(id, op.0, new_g);
                closed.push(false);
                stats.evaluated += 1;
                match eval.evaluate(&buf, None) {
                    Some(h) => {
                        h_of.push(h);
                        seq += 1;
                        let (k1, k2) = key(new_g, h);
                        open.push(Reverse((k1, k2, seq, new_g, sid)));
                    }
                    None => {
                        h_of.push(UNKNOWN);
                        stats.dead_ends += 1;
                    }
                }
            } else if astar && new_g < nodes.g[su] && h_of[su] != UNKNOWN {
                nodes.g[su] = new_g;
                nodes.parent[su] = id;
                nodes.op[su] = op.0;
                seq += 1;
                let (k1, k2) = key(new_g, h_of[su]);
                open.push(Reverse((k1, k2, seq, new_g, sid)));
            }
        }
    }
    let n = closed.len();
    let b = used(&registry, &nodes, &open, n);
    finish(exhausted(pruned), stats, &registry, b)
}
