//! LM-cut (Helmert & Domshlak 2009): repeatedly compute h_max, find a cut of the justification
//! graph between the state and the goal, count its cheapest cost and subtract it from every
//! operator in the cut. The sum of the cut costs is an admissible estimate.
//!
//! Only the first h_max of a state is computed in full. After a cut, costs only went down, and
//! only for the cut's operators, so h_max is updated incrementally as Fast Downward does: the
//! cheaper operators' effects are re-queued, and a fact that got cheaper re-examines only the
//! operators it justifies (their largest precondition is the only one whose drop matters).
//!
//! Costs live on ground operators, not on relaxed operators: a ground operator with conditional
//! effects stands for several relaxed operators, and charging them separately would count the one
//! action several times. Subtracting a cut's cost once per ground operator keeps the result a
//! cost partitioning over ground operators, hence admissible.

use std::time::Instant;

use super::additive::INF;
use super::queue::MinQueue;
use super::relaxed::{NONE, RelaxedTask};

/// Buffers of LM-cut, reused across evaluations.
#[derive(Debug)]
pub(crate) struct LmCutState {
    /// h_max value of each relaxed fact; the goal fact and the "true" fact come last.
    hmax: Vec<u64>,
    /// Per relaxed operator: its precondition with the largest h_max (its justification).
    supp: Vec<u32>,
    unsat: Vec<u32>,
    costs: Vec<u64>,
    queue: MinQueue,
    in_zone: Vec<bool>,
    reached: Vec<bool>,
    stack: Vec<u32>,
    cut: Vec<u32>,
    in_cut: Vec<bool>,
    action_seen: Vec<bool>,
    /// The ground operators whose cost the last cut lowered.
    lowered: Vec<u32>,
    /// When set, an evaluation past it stops cutting and returns the cuts so far (a smaller,
    /// still admissible value): one evaluation on a large task takes many cuts, each a pass over
    /// the task, and the search can only check its time bound between evaluations.
    pub(crate) deadline: Option<Instant>,
}

/// Cuts between two clock reads: a cut costs far more than a clock read, but not on tiny tasks.
const CUTS_PER_CLOCK_READ: u32 = 8;

impl LmCutState {
    pub(crate) fn new(rt: &RelaxedTask) -> Self {
        Self {
            hmax: vec![INF; rt.num_rfacts],
            supp: vec![NONE; rt.num_ops()],
            unsat: vec![0; rt.num_ops()],
            costs: rt.action_cost.clone(),
            queue: MinQueue::default(),
            in_zone: vec![false; rt.num_rfacts],
            reached: vec![false; rt.num_rfacts],
            stack: Vec::new(),
            cut: Vec::new(),
            in_cut: vec![false; rt.num_ops()],
            action_seen: vec![false; rt.action_cost.len()],
            lowered: Vec::new(),
            deadline: None,
        }
    }

    /// The LM-cut value of the packed state `words`, or `None` for a dead end.
    pub(crate) fn evaluate(&mut self, rt: &RelaxedTask, words: &[u64]) -> Option<u64> {
        self.costs.copy_from_slice(&rt.action_cost);
        let mut h = 0u64;
        let mut first = true;
        let mut cuts = 0u32;
        loop {
            cuts = cuts.wrapping_add(1);
            if cuts.is_multiple_of(CUTS_PER_CLOCK_READ)
                && self.deadline.is_some_and(|d| Instant::now() >= d)
            {
                return Some(h);
            }
            let hg = if first { self.hmax_run(rt, words) } else { self.hmax_update(rt) };
            first = false;
            if hg == INF {
                return None;
            }
            if hg == 0 {
                return Some(h);
            }
            self.mark_goal_zone(rt);
            self.find_cut(rt, words);
            let mut cut_cost = INF;
            for &o in &self.cut {
                cut_cost = cut_cost.min(self.costs[rt.action[o as usize] as usize]);
            }
            if cut_cost == INF || cut_cost == 0 {
                // Cannot happen with h_max > 0 (every cut operator costs > 0); stop safely.
                return Some(h);
            }
            h = h.saturating_add(cut_cost);
            self.lowered.clear();
            for &o in &self.cut {
                let a = rt.action[o as usize] as usize;
                if !self.action_seen[a] {
                    self.action_seen[a] = true;
                    self.costs[a] -= cut_cost;
                    self.lowered.push(a as u32);
                }
            }
            for &o in &self.cut {
                self.action_seen[rt.action[o as usize] as usize] = false;
                self.in_cut[o as usize] = false;
            }
        }
    }

    /// h_max of the goal (max over goal facts) under the current costs; records justifications.
    fn hmax_run(&mut self, rt: &RelaxedTask, words: &[u64]) -> u64 {
        self.hmax.fill(INF);
        self.unsat.copy_from_slice(&rt.pre_count);
        self.supp.fill(NONE);
        self.queue.clear();
        {
            let (hmax, queue) = (&mut self.hmax, &mut self.queue);
            rt.for_each_init(words, |f| {
                hmax[f as usize] = 0;
                queue.push(0, f);
            });
        }
        for &o in &rt.no_pre {
            let c = self.costs[rt.action[o as usize] as usize];
            self.reach(rt, o as usize, c);
        }
        while let Some((c, f)) = self.pop_settled() {
            let fu = f as usize;
            for &o in rt.ops_with_pre(fu) {
                let ou = o as usize;
                self.unsat[ou] -= 1;
                if self.unsat[ou] == 0 {
                    // Popped in non-decreasing order: the last precondition is a maximal one.
                    self.supp[ou] = f;
                    let total = c.saturating_add(self.costs[rt.action[ou] as usize]);
                    self.reach(rt, ou, total);
                }
            }
        }
        self.goal_hmax(rt)
    }

    /// h_max of the goal after the costs of the operators in `lowered` went down: re-queues the
    /// effects of their relaxed operators, then propagates decreases through the operators each
    /// cheaper fact justifies. Reachability is unchanged, so operators not enabled stay so.
    fn hmax_update(&mut self, rt: &RelaxedTask) -> u64 {
        self.queue.clear();
        for i in 0..self.lowered.len() {
            let a = self.lowered[i] as usize;
            let cost = self.costs[a];
            for o in rt.ops_of_action(a) {
                if !self.enabled(rt, o) {
                    continue;
                }
                let s = self.supp[o];
                let base = if s == NONE { 0 } else { self.hmax[s as usize] };
                self.reach(rt, o, base.saturating_add(cost));
            }
        }
        while let Some((c, f)) = self.pop_settled() {
            let fu = f as usize;
            for &o in rt.ops_with_pre(fu) {
                let ou = o as usize;
                if self.supp[ou] != f || self.unsat[ou] != 0 {
                    continue; // f is not what o's cost hangs on
                }
                // f got cheaper: o's largest precondition may now be another, cheaper one.
                let (mut best, mut best_cost) = (f, c);
                for &q in rt.pre_of_op(ou) {
                    let qc = self.hmax[q as usize];
                    if qc > best_cost {
                        best = q;
                        best_cost = qc;
                    }
                }
                self.supp[ou] = best;
                let total = best_cost.saturating_add(self.costs[rt.action[ou] as usize]);
                self.reach(rt, ou, total);
            }
        }
        self.goal_hmax(rt)
    }

    #[inline]
    fn reach(&mut self, rt: &RelaxedTask, o: usize, total: u64) {
        for &e in rt.eff_of_op(o) {
            if total < self.hmax[e as usize] {
                self.hmax[e as usize] = total;
                self.queue.push(total, e);
            }
        }
    }

    /// The next queued fact whose entry is not stale, with its h_max.
    #[inline]
    fn pop_settled(&mut self) -> Option<(u64, u32)> {
        while let Some((c, f)) = self.queue.pop() {
            if c <= self.hmax[f as usize] {
                return Some((c, f));
            }
        }
        None
    }

    /// h_max of the goal: the largest over the goal facts.
    fn goal_hmax(&self, rt: &RelaxedTask) -> u64 {
        rt.goal.iter().map(|&g| self.hmax[g as usize]).max().unwrap_or(0)
    }

    /// Whether relaxed operator `o` was reached by the last h_max run.
    #[inline]
    fn enabled(&self, rt: &RelaxedTask, o: usize) -> bool {
        self.unsat[o] == 0 || rt.pre_start[o] == rt.pre_start[o + 1]
    }

    /// The goal zone: facts from which the goal is reached through zero-cost operators in the
    /// justification graph. The artificial goal fact is implicit: its zone is the goal facts
    /// with maximal h_max, reached through zero-cost justifications.
    fn mark_goal_zone(&mut self, rt: &RelaxedTask) {
        self.in_zone.fill(false);
        self.stack.clear();
        let hg = self.goal_hmax(rt);
        // The artificial goal operator (cost 0) is justified by one goal fact of maximal h_max:
        // the first in goal order, as Fast Downward picks it.
        if let Some(&g) = rt.goal.iter().find(|&&g| self.hmax[g as usize] == hg) {
            self.in_zone[g as usize] = true;
            self.stack.push(g);
        }
        while let Some(f) = self.stack.pop() {
            for &o in rt.achievers(f as usize) {
                let ou = o as usize;
                if !self.enabled(rt, ou) || self.costs[rt.action[ou] as usize] != 0 {
                    continue;
                }
                let s = self.supp[ou];
                if s != NONE && !self.in_zone[s as usize] {
                    self.in_zone[s as usize] = true;
                    self.stack.push(s);
                }
            }
        }
    }

    /// The operators crossing from the part reachable from the state (without entering the goal
    /// zone) into the goal zone.
    fn find_cut(&mut self, rt: &RelaxedTask, words: &[u64]) {
        self.reached.fill(false);
        self.cut.clear();
        self.stack.clear();
        {
            let (reached, stack) = (&mut self.reached, &mut self.stack);
            rt.for_each_init(words, |f| {
                reached[f as usize] = true;
                stack.push(f);
            });
        }
        // Operators without preconditions hang off the always-true fact, reached first.
        for i in 0..rt.no_pre.len() {
            let o = rt.no_pre[i] as usize;
            self.cross(rt, o);
        }
        while let Some(f) = self.stack.pop() {
            for &o in rt.ops_with_pre(f as usize) {
                let ou = o as usize;
                if self.supp[ou] == f && self.enabled(rt, ou) {
                    self.cross(rt, ou);
                }
            }
        }
    }

    #[inline]
    fn cross(&mut self, rt: &RelaxedTask, o: usize) {
        for &e in rt.eff_of_op(o) {
            let eu = e as usize;
            if self.in_zone[eu] {
                if !self.in_cut[o] {
                    self.in_cut[o] = true;
                    self.cut.push(o as u32);
                }
            } else if !self.reached[eu] {
                self.reached[eu] = true;
                self.stack.push(e);
            }
        }
    }
}
