//! The landmark-count heuristic of LAMA (Richter & Westphal 2010): the cost of the landmarks a
//! search path has not reached yet, plus those it reached but needs again.
//!
//! Which landmarks are *accepted* depends on the path, not only on the state, so the sets are
//! kept per search node (one bitset per registered state, in state-id order): the root accepts
//! the landmarks true initially, and a new state accepts its parent's plus each landmark true in
//! it whose greedy-necessary parents were all accepted in the parent. An accepted landmark is
//! *required again* when it is false now and is a goal, or must hold right before a landmark not
//! accepted yet. Each landmark counts the cheapest cost of an operator achieving it (1 under
//! unit costs), so h is the number of landmarks left on unit-cost tasks.
//!
//! Preferred operators: the applicable operators that achieve a landmark that is still to come
//! (not accepted, or required again) and whose parents are all accepted, a "next" landmark. When
//! there is none, the search falls back to h_FF's relaxed-plan preferred operators.

use super::CostAdjust;
use super::relaxed::RelaxedTask;
use crate::landmarks::{LandmarkGraph, extract};
use crate::task::{OpId, Task, bit, set_bit, words_for};

/// The landmark graph of a task, the accepted sets of the states of one search, and buffers.
#[derive(Debug)]
pub(crate) struct LandmarkCount {
    rt: RelaxedTask,
    graph: LandmarkGraph,
    /// Per landmark: what reaching it costs at least (the cheapest achiever).
    cost: Vec<u64>,
    /// Words of one accepted set.
    words: usize,
    /// The accepted sets of the registered states, `words` words each, by state id.
    accepted: Vec<u64>,
    /// Per ground operator: the landmarks one of its effects belongs to
    /// (`achieves[achieves_start[a]..achieves_start[a + 1]]`).
    achieves_start: Vec<u32>,
    achieves: Vec<u32>,
    /// Per landmark, during one evaluation: whether it is still to come.
    future: Vec<bool>,
}

impl LandmarkCount {
    /// Finds the landmarks of `task` from its initial state (stopping early, with fewer
    /// landmarks, once `out_of_time` says so) and prices them under `adjust`.
    pub(crate) fn new(
        task: &Task,
        adjust: CostAdjust,
        out_of_time: &mut dyn FnMut() -> bool,
    ) -> Self {
        let rt = RelaxedTask::new(task);
        let graph = extract(task, &rt, task.initial_state().words(), out_of_time);
        let action_cost = |a: u32| adjust.apply(rt.action_cost[a as usize]);
        let mut of_fact: Vec<Vec<u32>> = vec![Vec::new(); rt.num_rfacts];
        let mut cost = Vec::with_capacity(graph.len());
        for (l, facts) in graph.facts.iter().enumerate() {
            let mut cheapest = u64::MAX;
            for &f in facts {
                of_fact[f as usize].push(l as u32);
                for &o in rt.achievers(f as usize) {
                    cheapest = cheapest.min(action_cost(rt.action[o as usize]));
                }
            }
            // No achiever: it holds initially, and if it is ever needed again, the state is a dead
            // end that h_FF reports; count it like a unit-cost landmark meanwhile.
            cost.push(if cheapest == u64::MAX { 1 } else { cheapest });
        }
        let mut achieves_start = vec![0u32];
        let mut achieves = Vec::new();
        for a in 0..rt.action_cost.len() {
            let first = achieves.len();
            for o in rt.ops_of_action(a) {
                for &e in rt.eff_of_op(o) {
                    achieves.extend_from_slice(&of_fact[e as usize]);
                }
            }
            achieves[first..].sort_unstable();
            let mut kept = first;
            for i in first..achieves.len() {
                if kept == first || achieves[kept - 1] != achieves[i] {
                    achieves[kept] = achieves[i];
                    kept += 1;
                }
            }
            achieves.truncate(kept);
            achieves_start.push(achieves.len() as u32);
        }
        let words = words_for(graph.len());
        let future = vec![false; graph.len()];
        Self { rt, graph, cost, words, accepted: Vec::new(), achieves_start, achieves, future }
    }

    /// Registers the root (state id 0) in the packed state `init`: it accepts what holds there.
    pub(crate) fn push_root(&mut self, init: &[u64]) {
        self.accepted.clear();
        self.accepted.resize(self.words, 0);
        for l in 0..self.graph.len() {
            if self.graph.holds(&self.rt, init, l) {
                set_bit(&mut self.accepted, l, true);
            }
        }
    }

    /// Registers the next state id, reached from state `parent` as the packed state `words`.
    pub(crate) fn push_child(&mut self, parent: u32, words: &[u64]) {
        let w = self.words;
        let from = parent as usize * w;
        self.accepted.extend_from_within(from..from + w);
        let to = self.accepted.len() - w;
        for l in 0..self.graph.len() {
            if bit(&self.accepted[from..from + w], l)
                || !self.graph.parents[l]
                    .iter()
                    .all(|&p| bit(&self.accepted[from..from + w], p as usize))
                || !self.graph.holds(&self.rt, words, l)
            {
                continue;
            }
            set_bit(&mut self.accepted[to..], l, true);
        }
    }

    /// h_LM of state `id`, the packed state `words` with the operators `applicable` there; fills
    /// `preferred` (sorted) with those of them that achieve a next landmark.
    pub(crate) fn evaluate(
        &mut self,
        id: u32,
        words: &[u64],
        applicable: &[OpId],
        preferred: &mut Vec<OpId>,
    ) -> u64 {
        let w = self.words;
        let accepted = &self.accepted[id as usize * w..(id as usize + 1) * w];
        let mut h = 0u64;
        for l in 0..self.graph.len() {
            let future = if !bit(accepted, l) {
                true
            } else {
                !self.graph.holds(&self.rt, words, l)
                    && (self.graph.is_goal[l]
                        || self.graph.children[l].iter().any(|&c| !bit(accepted, c as usize)))
            };
            self.future[l] = future;
            if future {
                h = h.saturating_add(self.cost[l]);
            }
        }
        preferred.clear();
        for &op in applicable {
            let a = op.index();
            let lms = &self.achieves
                [self.achieves_start[a] as usize..self.achieves_start[a + 1] as usize];
            let next = lms.iter().any(|&l| {
                self.future[l as usize]
                    && self.graph.parents[l as usize].iter().all(|&p| bit(accepted, p as usize))
            });
            if next {
                preferred.push(op);
            }
        }
        h
    }

    /// Bytes held by the accepted sets.
    pub(crate) fn bytes(&self) -> u64 {
        (self.accepted.capacity() * 8) as u64
    }
}
