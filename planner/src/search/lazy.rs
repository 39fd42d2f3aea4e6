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

use super::space::Space;
use super::{SearchConfig, limit_outcome};
use crate::heuristic::{CostAdjust, Evaluator, HeuristicKind};
use crate::limits::Limits;
use crate::plan::{Outcome, SearchResult};
use crate::task::{OpId, Task};

/// How many picks a new best h gives the preferred open lists (Fast Downward's and LAMA's
/// value); also [`super::lama`]'s.
pub(super) const BOOST: i64 = 1000;

/// A lazy open-list entry: (h of the parent, parent id, operator); also [`super::lama`]'s.
///
/// (parent, operator) is the insertion order, so ties stay first in, first out without a
/// sequence number (a third less memory per entry, which is most of a lazy search's memory):
/// states are expanded in increasing id order (a new state is registered, then expanded before
/// the next one is), and one state's successors are queued in increasing operator order.
pub(super) type Entry = Reverse<(u64, u32, u32)>;

pub(crate) fn run(
    task: &Task,
    config: &SearchConfig,
    limits: &Limits,
    start: Instant,
) -> SearchResult {
    let adjust = CostAdjust::satisficing(task, config.cost_type);
    let mut eval = Evaluator::new(task, config.heuristic, adjust);
    let use_pref = config.preferred_operators && eval.has_preferred();
    let mut space = Space::new(task, limits, start);
    // A blind evaluation costs less than the clock read of a deadline check.
    let timed_evaluations = config.heuristic != HeuristicKind::Blind;

    let mut regular: BinaryHeap<Entry> = BinaryHeap::new();
    let mut preferred_list: BinaryHeap<Entry> = BinaryHeap::new();
    let mut priority = [0i64; 2];
    let mut best_h = u64::MAX;
    let mut pref: Vec<OpId> = Vec::new();

    // `current` is the state to expand next, with its h and preferred operators in `pref`.
    let mut current = Space::ROOT;
    let init = task.initial_state().words();
    if task.goal.holds_in(init) {
        let outcome = space.solved(task, current);
        return space.finish(outcome, 0);
    }
    space.stats.evaluated += 1;
    let Some(mut current_h) = eval.evaluate(init, use_pref.then_some(&mut pref)) else {
        space.stats.dead_ends += 1;
        return space.finish(Outcome::Unsolvable, 0);
    };
    space.stats.initial_h = Some(current_h);
    if space.out_of_time() {
        return space.finish(Outcome::OutOfTime, 0);
    }

    loop {
        // Expand `current`.
        space.stats.expanded += 1;
        if current_h < best_h {
            best_h = current_h;
            if use_pref {
                priority[1] -= BOOST;
            }
        }
        let g = space.nodes.g[current as usize];
        space.expand(task, current);
        for i in 0..space.applicable.len() {
            let op = space.applicable[i];
            if !space.admit_lazy(task, op, g, config.bound) {
                continue;
            }
            regular.push(Reverse((current_h, current, op.0)));
            if use_pref && pref.binary_search(&op).is_ok() {
                preferred_list.push(Reverse((current_h, current, op.0)));
            }
        }

        // Fetch the next new state.
        loop {
            if let Some(hit) = space.check(|| used(&regular, &preferred_list)) {
                let b = used(&regular, &preferred_list);
                return space.finish(limit_outcome(hit), b);
            }
            let pick = if preferred_list.is_empty() {
                0
            } else if regular.is_empty() || priority[1] < priority[0] {
                1
            } else {
                0
            };
            let entry = if pick == 1 { preferred_list.pop() } else { regular.pop() };
            let Some(Reverse((_, parent, op))) = entry else {
                let b = used(&regular, &preferred_list);
                let outcome = space.exhausted();
                return space.finish(outcome, b);
            };
            priority[pick] += 1;
            let Some(id) = space.open_lazy(task, parent, op) else {
                continue;
            };
            if task.goal.holds_in(&space.buf) {
                let b = used(&regular, &preferred_list);
                let outcome = space.solved(task, id);
                return space.finish(outcome, b);
            }
            space.stats.evaluated += 1;
            let evaluated = eval.evaluate(&space.buf, use_pref.then_some(&mut pref));
            if timed_evaluations && space.out_of_time() {
                let b = used(&regular, &preferred_list);
                return space.finish(Outcome::OutOfTime, b);
            }
            match evaluated {
                Some(h) => {
                    current = id;
                    current_h = h;
                    break;
                }
                None => space.stats.dead_ends += 1,
            }
        }
    }
}

/// The open lists' estimated memory use in bytes.
fn used(a: &BinaryHeap<Entry>, b: &BinaryHeap<Entry>) -> u64 {
    ((a.capacity() + b.capacity()) * std::mem::size_of::<Entry>()) as u64
}
