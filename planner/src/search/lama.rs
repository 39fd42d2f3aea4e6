//! LAMA's first search (Richter & Westphal 2010): lazy greedy best-first search alternating
//! between h_FF and the landmark-count heuristic h_LM, each with a regular open list and one of
//! successors reached by that heuristic's preferred operators (h_LM's achieve a next landmark,
//! and fall back to h_FF's when none does). The four lists take turns by priority (each pick costs its list 1); whenever
//! either heuristic reaches a better value than ever before, both preferred lists gain
//! [`BOOST`] picks. Ties are first in, first out; states already seen are not reopened.
//!
//! With [`SearchConfig::type_based`] (the default) a fifth list takes its turn in the
//! alternation: type-based exploration ([`super::type_based`]), a random (h_FF, g) bucket's
//! random entry, as Fast Downward's `type_based([hff, g()])` in an `alt`. It is not boosted; its
//! picks are what take the search back out of a plateau whose dead ends neither heuristic sees
//! (childsnack's resource counts).
//!
//! Evaluation is deferred as in [`super::lazy`]: entries are (parent, operator) keyed by the
//! parent's h; the successor is generated, its landmarks accepted and both heuristics evaluated
//! when the entry is taken out. Under action costs the heuristics count what
//! [`super::SearchConfig::cost_type`] says: one per action by default, as lama-first does.

use std::time::Instant;

use super::batched::{BatchedList, Successors};
use super::lazy::BOOST;
use super::space::Space;
use super::type_based::TypeBasedList;
use super::{SearchConfig, limit_outcome};
use crate::heuristic::landmark_count::LandmarkCount;
use crate::heuristic::{CostAdjust, Evaluator, HeuristicKind};
use crate::limits::Limits;
use crate::plan::{SearchOutcome, SearchResult};
use crate::task::{OpId, Task};

/// The ordered open lists: h_FF all, h_FF preferred, h_LM all, h_LM preferred.
type Lists = [BatchedList; 4];

/// The arena's operator sets of an expansion: all queued successors (both regular lists), those
/// h_FF prefers, those h_LM prefers.
const ALL: usize = 0;
const PREF_FF: usize = 1;
const PREF_LM: usize = 2;

/// The arena set each list takes its successors from.
const SET_OF: [usize; 4] = [ALL, PREF_FF, ALL, PREF_LM];

/// The preferred lists, which a boost favours.
const PREFERRED: [usize; 2] = [1, 3];

/// The alternation's index of the type-based list ([`SearchConfig::type_based`]), after the four.
const TYPE_BASED: usize = 4;

pub(crate) fn run(
    task: &Task,
    config: &SearchConfig,
    limits: &Limits,
    start: Instant,
) -> SearchResult {
    run_weighted(task, config, limits, start, None)
}

/// With `weighted = Some((w, cap))`, LAMA's later searches (lazy weighted A*): entries are keyed
/// by the successor's g (real costs) plus `w` times the parent's h, and the search gives up
/// after `cap` evaluated states with [`SearchOutcome::OutOfTime`] (the anytime rounds tell the two apart).
/// States are not reopened, so running out of states proves nothing about cheaper plans.
pub(crate) fn run_weighted(
    task: &Task,
    config: &SearchConfig,
    limits: &Limits,
    start: Instant,
    weighted: Option<(u64, u64)>,
) -> SearchResult {
    let mut space = Space::new(task, limits, start);
    space.keep_one_per_orbit(task);
    let adjust = CostAdjust::satisficing(task, config.cost_type);
    let init = task.initial_state().words();
    if task.goal.holds_in(init) {
        let outcome = space.solved(task, Space::ROOT);
        return space.finish(outcome, 0);
    }
    let mut ff = Evaluator::new(task, HeuristicKind::Ff, adjust);
    let mut lm = LandmarkCount::new(task, adjust, &mut || space.out_of_time());
    if space.out_of_time() {
        return space.finish(SearchOutcome::OutOfTime, 0);
    }
    lm.push_root(init);
    let mut lists: Lists = SET_OF.map(BatchedList::new);
    let mut arena = Successors::default();
    // Per operator: the last expansion that queued it (the bound may leave some out).
    let mut admitted = vec![0u64; task.operators().len()];
    let mut expansion = 0u64;
    // Neighbouring successors share a key unless a weighted search's costs tell them apart.
    let same_run =
        |a: OpId, b: OpId| weighted.is_none() || task.operator(a).cost == task.operator(b).cost;
    let mut priority = [0i64; 5];
    let mut best = [u64::MAX; 2];
    let mut pref_ff: Vec<OpId> = Vec::new();
    let mut pref_lm: Vec<OpId> = Vec::new();
    // Type-based exploration in the first search only: the weighted ones order by g + w h.
    let mut explore = (config.type_based && weighted.is_none()).then(TypeBasedList::new);
    let used =
        |lists: &Lists, arena: &Successors, lm: &LandmarkCount, tb: &Option<TypeBasedList>| {
            lists.iter().map(BatchedList::bytes).sum::<u64>()
                + arena.bytes()
                + lm.bytes()
                + tb.as_ref().map_or(0, TypeBasedList::bytes)
        };

    // `current` is the state to expand next: its h values, preferred operators, and (in
    // `space.applicable`) its applicable operators are loaded.
    let mut current = Space::ROOT;
    space.stats.evaluated += 1;
    let Some(h_ff) = ff.evaluate(init, Some(&mut pref_ff)) else {
        space.stats.dead_ends += 1;
        return space.finish(SearchOutcome::Unsolvable, 0);
    };
    space.expand(task, current);
    let h_lm = lm.evaluate(current, &space.state, &space.applicable, &mut pref_lm);
    let mut h = [h_ff, h_lm];
    space.stats.initial_h = Some(h_ff);
    if space.out_of_time() {
        return space.finish(SearchOutcome::OutOfTime, used(&lists, &arena, &lm, &explore));
    }

    loop {
        if weighted.is_some_and(|(_, cap)| space.stats.evaluated >= cap) {
            let b = used(&lists, &arena, &lm, &explore);
            return space.finish(SearchOutcome::OutOfTime, b);
        }
        space.stats.expanded += 1;
        let mut progress = false;
        for (b, &v) in best.iter_mut().zip(&h) {
            if v < *b {
                *b = v;
                progress = true;
            }
        }
        if progress {
            for p in PREFERRED {
                priority[p] -= BOOST;
            }
        }
        let g = space.nodes.g[current as usize];
        expansion += 1;
        for i in 0..space.applicable.len() {
            let op = space.applicable[i];
            if space.admit_lazy(task, op, g, config.bound) {
                admitted[op.index()] = expansion;
            }
        }
        // Each preferred list takes its own heuristic's preferred operators; the landmark one
        // falls back to h_FF's when no operator achieves a next landmark.
        let lm_preferred = if pref_lm.is_empty() { &pref_ff } else { &pref_lm };
        let sets = [None, Some(&pref_ff), Some(lm_preferred)];
        arena.begin(current);
        for (set, preferred) in sets.into_iter().enumerate() {
            for &op in &space.applicable {
                if admitted[op.index()] == expansion
                    && preferred.is_none_or(|p| p.binary_search(&op).is_ok())
                {
                    arena.push(current, set, op);
                }
            }
        }
        for (l, list) in lists.iter_mut().enumerate() {
            let hv = h[l / 2];
            let key = |op: OpId| match weighted {
                Some((w, _)) => {
                    g.saturating_add(task.operator(op).cost).saturating_add(w.saturating_mul(hv))
                }
                None => hv,
            };
            list.push_all(&arena, current, same_run, key);
        }
        if let Some(tb) = &mut explore {
            // One run per successor g, split where the operators' costs differ.
            let ops = arena.get(current, ALL);
            let cost = |i: usize| task.operators[ops[i] as usize].cost;
            let mut from = 0;
            for i in 1..=ops.len() {
                if i == ops.len() || cost(i) != cost(from) {
                    let key = (h[0], g.saturating_add(cost(from)));
                    tb.push_run(key, current, from as u32, i as u32);
                    from = i;
                }
            }
        }

        // Fetch the next new state that is not a dead end.
        loop {
            if let Some(hit) = space.check(|| used(&lists, &arena, &lm, &explore)) {
                let b = used(&lists, &arena, &lm, &explore);
                return space.finish(limit_outcome(hit), b);
            }
            // The non-empty list with the lowest priority; ties go to the lower index.
            let tb_open = explore.as_ref().is_some_and(|tb| !tb.is_empty());
            let pick = (0..5)
                .filter(|&l| if l == TYPE_BASED { tb_open } else { !lists[l].is_empty() })
                .min_by_key(|&l| (priority[l], l));
            let Some(pick) = pick else {
                let b = used(&lists, &arena, &lm, &explore);
                let outcome = space.exhausted();
                return space.finish(outcome, b);
            };
            priority[pick] += 1;
            let popped = match (&mut explore, pick) {
                (Some(tb), TYPE_BASED) => {
                    tb.pop().map(|(parent, i)| (parent, arena.get(parent, ALL)[i as usize]))
                }
                _ => lists[pick].pop(&arena, same_run),
            };
            let Some((parent, op)) = popped else {
                continue; // cannot happen: the list was not empty
            };
            let Some(id) = space.open_lazy(task, parent, op) else {
                continue;
            };
            lm.push_child(parent, &space.buf);
            if task.goal.holds_in(&space.buf) {
                let b = used(&lists, &arena, &lm, &explore);
                let outcome = space.solved(task, id);
                return space.finish(outcome, b);
            }
            space.stats.evaluated += 1;
            let evaluated = ff.evaluate(&space.buf, Some(&mut pref_ff));
            if space.out_of_time() {
                let b = used(&lists, &arena, &lm, &explore);
                return space.finish(SearchOutcome::OutOfTime, b);
            }
            let Some(h_ff) = evaluated else {
                space.stats.dead_ends += 1;
                continue;
            };
            space.expand(task, id);
            let h_lm = lm.evaluate(id, &space.state, &space.applicable, &mut pref_lm);
            current = id;
            h = [h_ff, h_lm];
            break;
        }
    }
}
