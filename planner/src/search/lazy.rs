//! Lazy greedy best-first search with preferred operators (Fast Downward's `lazy_greedy`, as in
//! LAMA's first iteration).
//!
//! Open-list entries are (parent state, operator) pairs keyed by the parent's h; the successor is
//! generated and evaluated only when its entry is taken out. Two open lists alternate: all
//! successors, and those reached by preferred operators; whenever the search finds a state with a
//! better h than any before, the preferred list is boosted for the next 1000 picks. Ties are first
//! in, first out. States already seen are not reopened.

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

/// How much a new best h favours the preferred open list (Fast Downward's default).
const BOOST: i64 = 1000;

/// (h of the parent, insertion order, parent id, operator).
type Entry = Reverse<(u64, u64, u32, u32)>;

pub(crate) fn run(
    task: &Task,
    config: &SearchConfig,
    limits: &Limits,
    start: Instant,
) -> SearchResult {
    let adjust = if task.is_unit_cost() { CostAdjust::Real } else { CostAdjust::PlusOne };
    let mut eval = Evaluator::new(task, config.heuristic, adjust);
    let use_pref = config.preferred_operators && eval.has_preferred();
    let succ = SuccessorGenerator::new(task);
    let words = words_for(task.num_facts());
    let mut registry = Registry::new(words);
    let mut nodes = Nodes::default();
    let mut stats = SearchStats::default();
    let mut checker = LimitChecker::new(limits, start);

    let mut regular: BinaryHeap<Entry> = BinaryHeap::new();
    let mut preferred_list: BinaryHeap<Entry> = BinaryHeap::new();
    let mut priority = [0i64; 2];
    let mut seq = 0u64;
    let mut best_h = u64::MAX;
    let mut pruned = false;

    let mut applicable: Vec<OpId> = Vec::new();
    let mut pref: Vec<OpId> = Vec::new();
    let mut buf = vec![0u64; words];

    let init = task.initial_state().words();
    let (root, _) = registry.insert(init);
    nodes.push(Nodes::NO_PARENT, 0, 0);
    let finish = |outcome: Outcome, mut stats: SearchStats, registry: &Registry, bytes: u64| {
        stats.registered = registry.len() as u64;
        stats.peak_memory_bytes = stats.peak_memory_bytes.max(bytes);
        SearchResult { outcome, stats }
    };

    // `current` is the state to expand next, with its h and preferred operators in `pref`.
    let mut current = root;
    if task.goal.holds_in(init) {
        return finish(solved(task, &nodes, root), stats, &registry, 0);
    }
    stats.evaluated += 1;
    let Some(mut current_h) = eval.evaluate(init, use_pref.then_some(&mut pref)) else {
        stats.dead_ends += 1;
        return finish(Outcome::Unsolvable, stats, &registry, 0);
    };
    stats.initial_h = Some(current_h);

    loop {
        // Expand `current`.
        stats.expanded += 1;
        if current_h < best_h {
            best_h = current_h;
            if use_pref {
                priority[1] -= BOOST;
            }
        }
        let g = nodes.g[current as usize];
        succ.applicable(task, registry.get(current), &mut applicable);
        for &op in &applicable {
            let cost = task.operators[op.index()].cost;
            if config.bound.is_some_and(|b| g.saturating_add(cost) >= b) {
                pruned = true;
                continue;
            }
            seq += 1;
            stats.generated += 1;
            regular.push(Reverse((current_h, seq, current, op.0)));
            if use_pref && pref.binary_search(&op).is_ok() {
                preferred_list.push(Reverse((current_h, seq, current, op.0)));
            }
        }

        // Fetch the next new state.
        loop {
            if let Some(hit) = checker.check(|| used(&registry, &nodes, &regular, &preferred_list))
            {
                let b = used(&registry, &nodes, &regular, &preferred_list);
                return finish(limit_outcome(hit), stats, &registry, b);
            }
            let pick = if preferred_list.is_empty() {
                0
            } else if regular.is_empty() || priority[1] < priority[0] {
                1
            } else {
                0
            };
            let entry = if pick == 1 { preferred_list.pop() } else { regular.pop() };
            let Some(Reverse((_, _, parent, op))) = entry else {
                let b = used(&registry, &nodes, &regular, &preferred_list);
                return finish(exhausted(pruned), stats, &registry, b);
            };
            priority[pick] += 1;
            let o = &task.operators[op as usize];
            apply_into(o, registry.get(parent), &mut buf);
            let (id, is_new) = registry.insert(&buf);
            if !is_new {
                continue;
            }
            let g = nodes.g[parent as usize] + o.cost;
            nodes.push(parent, op, g);
            if task.goal.holds_in(&buf) {
                let b = used(&registry, &nodes, &regular, &preferred_list);
                return finish(solved(task, &nodes, id), stats, &registry, b);
            }
            stats.evaluated += 1;
            match eval.evaluate(&buf, use_pref.then_some(&mut pref)) {
                Some(h) => {
                    current = id;
                    current_h = h;
                    break;
                }
                None => stats.dead_ends += 1,
            }
        }
    }
}

/// The search's estimated memory use in bytes.
fn used(registry: &Registry, nodes: &Nodes, a: &BinaryHeap<Entry>, b: &BinaryHeap<Entry>) -> u64 {
    registry.bytes()
        + nodes.bytes()
        + ((a.capacity() + b.capacity()) * std::mem::size_of::<Entry>()) as u64
}
