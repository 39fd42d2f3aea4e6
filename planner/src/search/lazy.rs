//! Lazy greedy best-first search with preferred operators (Fast Downward's `lazy_greedy`, as in
//! LAMA's first iteration).
//!
//! Open-list entries are (parent state, operator) pairs keyed by the parent's h; the successor is
//! generated and evaluated only when its entry is taken out. Two open lists alternate: all
//! successors, and those reached by preferred operators; whenever the search finds a state with a
//! better h than any before, the preferred list is boosted for the next 1000 picks. Ties are first
//! in, first out (each expansion's successors are stored once, as runs: [`super::batched`]).
//! States already seen are not reopened.

use std::time::Instant;

use super::batched::{BatchedList, Successors};
use super::space::Space;
use super::{SearchConfig, limit_outcome};
use crate::heuristic::{CostAdjust, Evaluator, HeuristicKind};
use crate::limits::Limits;
use crate::plan::{SearchOutcome, SearchResult};
use crate::task::{OpId, Task};

/// How many picks a new best h gives the preferred open lists (Fast Downward's and LAMA's
/// value); also [`super::lama`]'s.
pub(super) const BOOST: i64 = 1000;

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
    space.keep_one_per_orbit(task);
    // A blind evaluation costs less than the clock read of a deadline check.
    let timed_evaluations = config.heuristic != HeuristicKind::Blind;

    // One run per expansion and list: every key is the parent's h.
    let same_run = |_: OpId, _: OpId| true;
    let mut arena = Successors::default();
    let mut regular = BatchedList::new(0);
    let mut preferred_list = BatchedList::new(1);
    let mut priority = [0i64; 2];
    let mut best_h = u64::MAX;
    let mut pref: Vec<OpId> = Vec::new();
    let mut queued: Vec<OpId> = Vec::new();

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
        return space.finish(SearchOutcome::Unsolvable, 0);
    };
    space.stats.initial_h = Some(current_h);
    if space.out_of_time() {
        return space.finish(SearchOutcome::OutOfTime, 0);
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
        queued.clear();
        for i in 0..space.applicable.len() {
            let op = space.applicable[i];
            if !space.admit_lazy(task, op, g, config.bound) {
                continue;
            }
            queued.push(op);
        }
        arena.begin(current);
        for &op in &queued {
            arena.push(current, 0, op);
        }
        if use_pref {
            for &op in queued.iter().filter(|op| pref.binary_search(op).is_ok()) {
                arena.push(current, 1, op);
            }
        }
        regular.push_all(&arena, current, same_run, |_| current_h);
        preferred_list.push_all(&arena, current, same_run, |_| current_h);

        // Fetch the next new state.
        loop {
            if let Some(hit) = space.check(|| used(&regular, &preferred_list, &arena)) {
                let b = used(&regular, &preferred_list, &arena);
                return space.finish(limit_outcome(hit), b);
            }
            let pick = if preferred_list.is_empty() {
                0
            } else if regular.is_empty() || priority[1] < priority[0] {
                1
            } else {
                0
            };
            let list = if pick == 1 { &mut preferred_list } else { &mut regular };
            let Some((parent, op)) = list.pop(&arena, same_run) else {
                let b = used(&regular, &preferred_list, &arena);
                let outcome = space.exhausted();
                return space.finish(outcome, b);
            };
            priority[pick] += 1;
            let Some(id) = space.open_lazy(task, parent, op) else {
                continue;
            };
            if task.goal.holds_in(&space.buf) {
                let b = used(&regular, &preferred_list, &arena);
                let outcome = space.solved(task, id);
                return space.finish(outcome, b);
            }
            space.stats.evaluated += 1;
            let evaluated = eval.evaluate(&space.buf, use_pref.then_some(&mut pref));
            if timed_evaluations && space.out_of_time() {
                let b = used(&regular, &preferred_list, &arena);
                return space.finish(SearchOutcome::OutOfTime, b);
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
fn used(a: &BatchedList, b: &BatchedList, arena: &Successors) -> u64 {
    a.bytes() + b.bytes() + arena.bytes()
}
