//! Eager best-first search: A* (key g + w·h, weight w = 1 unless weighted, ties on lower h, then
//! first in) and greedy best-first
//! (key h, then first in). Successors are evaluated when generated. A* reopens a state reached
//! again more cheaply, so it stays optimal with admissible but inconsistent heuristics; the
//! greedy search never reopens.
//!
//! Deferred evaluation ([`SearchConfig::deferred_evaluation`], A* with LM-cut and w = 1): a
//! successor is queued under the landmarks it inherits from its parent (those without the
//! operator that reached it, which stay landmarks there, Pommerening & Helmert 2013), and LM-cut
//! runs only when it is first taken out. If its value raises its key it goes back; otherwise it
//! is expanded at once. Every key is still a lower bound on the cost of a plan through its state,
//! so the first goal taken out is optimal; the states whose inherited bound already keeps them
//! behind the goal are never evaluated (logistics p04: 43,523 evaluations instead of 74,111).

use std::cmp::Reverse;
use std::collections::BinaryHeap;
use std::time::Instant;

use super::space::Space;
use super::{SearchConfig, limit_outcome};
use crate::heuristic::{CostAdjust, Evaluator, HeuristicKind};
use crate::limits::Limits;
use crate::plan::{SearchOutcome, SearchResult};
use crate::task::{OpId, Task};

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
    weight: u64,
    max_evaluations: Option<u64>,
) -> SearchResult {
    let adjust = if astar || task.is_unit_cost() { CostAdjust::Real } else { CostAdjust::PlusOne };
    let mut eval = Evaluator::new(task, config.heuristic, adjust);
    let mut space = Space::new(task, limits, start);
    eval.set_deadline(space.deadline());
    // A quarter of the memory bound for the heuristic's per-state landmarks: beyond it the
    // search gets slower, not killed.
    eval.set_store_budget(limits.memory_bytes / 4);
    // Per state: its h, or until it is evaluated (`exact` false) the bound it was queued with.
    let mut h_of: Vec<u64> = Vec::new();
    let mut exact: Vec<bool> = Vec::new();
    // Not in the anytime rounds: their evaluation budget would buy other rounds.
    let deferred = config.deferred_evaluation
        && astar
        && weight == 1
        && max_evaluations.is_none()
        && eval.bounds_successors();
    let mut closed: Vec<bool> = Vec::new();
    let mut open: BinaryHeap<Entry> = BinaryHeap::new();
    let mut seq = 0u64;

    let key = |g: u64, h: u64| {
        if astar { (g.saturating_add(h.saturating_mul(weight)), h) } else { (h, 0) }
    };
    // The open list, the per-state h and flags, and what the heuristic keeps per state.
    let used = |open: &BinaryHeap<Entry>, n: usize, eval: &Evaluator| {
        (n * 10) as u64 + (open.capacity() * 40) as u64 + eval.bytes()
    };
    // A blind evaluation costs less than the clock read of a deadline check.
    let timed_evaluations = config.heuristic != HeuristicKind::Blind;

    let root = Space::ROOT;
    space.stats.evaluated += 1;
    let Some(h0) = eval.evaluate_state(root, task.initial_state().words(), None, None) else {
        space.stats.dead_ends += 1;
        return space.finish(SearchOutcome::Unsolvable, 0);
    };
    space.stats.initial_h = Some(h0);
    if space.out_of_time() {
        return space.finish(SearchOutcome::OutOfTime, 0);
    }
    h_of.push(h0);
    exact.push(true);
    closed.push(false);
    let (k1, k2) = key(0, h0);
    open.push(Reverse((k1, k2, seq, 0, root)));

    while let Some(Reverse((popped_key, _, _, g, id))) = open.pop() {
        let n = closed.len();
        if let Some(hit) = space.check(|| used(&open, n, &eval)) {
            let b = used(&open, n, &eval);
            return space.finish(limit_outcome(hit), b);
        }
        let idu = id as usize;
        if g > space.nodes.g[idu] || (closed[idu] && !astar) {
            continue; // a stale entry
        }
        if closed[idu] {
            space.stats.reopened += 1;
        }
        let is_goal = task.goal.holds_in(space.registry.get(id));
        // A deferred state is evaluated now (a goal needs no value: its bound is 0, so its key
        // is its g, the least in the queue).
        if !exact[idu] && !is_goal {
            let parent = space.nodes.parent[idu];
            eval.set_parent(parent, space.registry.get(parent));
            space.stats.evaluated += 1;
            exact[idu] = true;
            let via = OpId(space.nodes.op[idu]);
            let value = eval.evaluate_state(id, space.registry.get(id), Some(via), None);
            if timed_evaluations && space.out_of_time() {
                let b = used(&open, n, &eval);
                return space.finish(SearchOutcome::OutOfTime, b);
            }
            let Some(h) = value else {
                h_of[idu] = UNKNOWN;
                space.stats.dead_ends += 1;
                continue;
            };
            h_of[idu] = h;
            let (k1, k2) = key(g, h);
            if k1 > popped_key {
                seq += 1;
                open.push(Reverse((k1, k2, seq, g, id)));
                continue;
            }
        }
        if is_goal {
            let b = used(&open, n, &eval);
            let outcome = space.solved(task, id);
            return space.finish(outcome, b);
        }
        if max_evaluations.is_some_and(|m| space.stats.evaluated >= m) {
            // The caller's budget (anytime rounds), reported as a time bound it tells apart.
            let b = used(&open, n, &eval);
            return space.finish(SearchOutcome::OutOfTime, b);
        }
        closed[idu] = true;
        space.stats.expanded += 1;
        space.expand(task, id);
        eval.set_parent(id, &space.state);
        for i in 0..space.applicable.len() {
            let op = space.applicable[i];
            let Some((sid, is_new, new_g)) = space.generate(task, op, g, config.bound) else {
                continue;
            };
            let su = sid as usize;
            if is_new && deferred {
                space.nodes.push(id, op.0, new_g);
                closed.push(false);
                // h(parent) − cost(op) is a bound too (h is admissible); the inherited
                // landmarks are usually the tighter one.
                let by_parent = h_of[idu].saturating_sub(task.operator(op).cost);
                let bound = eval.successor_bound(op).map_or(by_parent, |b| b.max(by_parent));
                h_of.push(bound);
                exact.push(false);
                seq += 1;
                let (k1, k2) = key(new_g, bound);
                open.push(Reverse((k1, k2, seq, new_g, sid)));
            } else if is_new {
                space.nodes.push(id, op.0, new_g);
                closed.push(false);
                exact.push(true);
                space.stats.evaluated += 1;
                match eval.evaluate_state(sid, &space.buf, Some(op), None) {
                    Some(h) => {
                        h_of.push(h);
                        seq += 1;
                        let (k1, k2) = key(new_g, h);
                        open.push(Reverse((k1, k2, seq, new_g, sid)));
                    }
                    None => {
                        h_of.push(UNKNOWN);
                        space.stats.dead_ends += 1;
                    }
                }
                if timed_evaluations && space.out_of_time() {
                    let b = used(&open, closed.len(), &eval);
                    return space.finish(SearchOutcome::OutOfTime, b);
                }
            } else if astar && new_g < space.nodes.g[su] && h_of[su] != UNKNOWN {
                space.nodes.g[su] = new_g;
                space.nodes.parent[su] = id;
                space.nodes.op[su] = op.0;
                seq += 1;
                let (k1, k2) = key(new_g, h_of[su]);
                open.push(Reverse((k1, k2, seq, new_g, sid)));
            }
        }
    }
    let n = closed.len();
    let b = used(&open, n, &eval);
    let outcome = space.exhausted();
    space.finish(outcome, b)
}
