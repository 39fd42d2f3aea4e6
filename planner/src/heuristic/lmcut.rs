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

use super::additive::INF;
use super::cut_store::CutStore;
use super::queue::MinQueue;
use super::relaxed::{NONE, RelaxedTask};

/// Buffers of LM-cut, reused across evaluations.
#[derive(Debug)]
pub(crate) struct LmCutState {
    /// h_max value of each relaxed fact; the goal fact and the "true" fact come last.
    hmax: Vec<u64>,
    /// Per relaxed operator: its precondition with the largest h_max (its justification).
    supp: Vec<u32>,
    /// The justification graph as lists: per fact, the first operator it justifies
    /// (`supp[o] == f`), and per operator the next and previous on its fact's list. The forward
    /// search of a cut and the h_max update walk these instead of every operator a fact is a
    /// precondition of.
    justified_head: Vec<u32>,
    justified_next: Vec<u32>,
    justified_prev: Vec<u32>,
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
    pub(crate) deadline: crate::limits::Deadline,
    /// The landmarks of the evaluated states.
    store: CutStore,
    /// The landmarks of the last [`Self::set_parent`], the costs they leave and their sum
    /// (`None`: no parent, or a dead end).
    parent: Vec<u32>,
    parent_costs: Vec<u64>,
    parent_h: Option<u64>,
    /// The state of the last [`Self::set_parent`]: set again, nothing changes.
    parent_id: Option<u32>,
    /// The landmark ids of the state being evaluated.
    found: Vec<u32>,
    /// Bytes the store may grow to; a state evaluated beyond them stores nothing.
    pub(crate) store_budget: u64,
    /// Past the budget: where the landmarks of parents computed again start in the store.
    scratch_from: Option<usize>,
}

/// Cuts between two clock reads: a cut costs far more than a clock read, but not on tiny tasks.
const CUTS_PER_CLOCK_READ: u32 = 8;

impl LmCutState {
    pub(crate) fn new(rt: &RelaxedTask) -> Self {
        Self {
            hmax: vec![INF; rt.num_rfacts],
            supp: vec![NONE; rt.num_ops()],
            justified_head: vec![NONE; rt.num_rfacts],
            justified_next: vec![NONE; rt.num_ops()],
            justified_prev: vec![NONE; rt.num_ops()],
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
            deadline: crate::limits::Deadline::default(),
            store: CutStore::default(),
            parent: Vec::new(),
            parent_costs: Vec::new(),
            parent_h: None,
            parent_id: None,
            found: Vec::new(),
            store_budget: u64::MAX,
            scratch_from: None,
        }
    }

    /// The LM-cut value of the packed state `words`, or `None` for a dead end.
    pub(crate) fn evaluate(&mut self, rt: &RelaxedTask, words: &[u64]) -> Option<u64> {
        self.costs.copy_from_slice(&rt.action_cost);
        self.cut_all(rt, words, 0, false)
    }

    /// Makes state `id` (packed `words`) the parent of the next [`Self::evaluate_state`] calls:
    /// loads its stored landmarks and the costs they leave, or computes them when none are
    /// stored (a state evaluated some other way).
    pub(crate) fn set_parent(&mut self, rt: &RelaxedTask, id: u32, words: &[u64]) {
        if self.parent_id == Some(id) {
            return;
        }
        self.parent_id = Some(id);
        self.parent.clear();
        self.costs.copy_from_slice(&rt.action_cost);
        if let Some(lms) = self.store.of_state(id) {
            self.parent.extend_from_slice(lms);
            let mut h = 0u64;
            for &l in &self.parent {
                let c = self.store.cost(l);
                h = h.saturating_add(c);
                for &a in self.store.members(l) {
                    // A state's landmarks are a cost partitioning: never more than the cost.
                    debug_assert!(self.costs[a as usize] >= c);
                    self.costs[a as usize] = self.costs[a as usize].saturating_sub(c);
                }
            }
            self.parent_h = Some(h);
        } else {
            // Past the budget no state holds the landmarks of the last parent computed here, so
            // they are dropped before this one's are added: the store stops growing.
            if self.store.bytes() >= self.store_budget {
                match self.scratch_from {
                    Some(n) => self.store.truncate_landmarks(n),
                    None => self.scratch_from = Some(self.store.num_landmarks()),
                }
            }
            self.found.clear();
            self.parent_h = self.cut_all(rt, words, 0, true);
            self.parent.extend_from_slice(&self.found);
        }
        self.parent_costs.clone_from(&self.costs);
    }

    /// The value of state `id` (packed `words`), and its landmarks stored for its expansion.
    /// With `via = Some(op)`, the state is reached by ground operator `op` from the state of the
    /// last [`Self::set_parent`], and LM-cut is incremental (Pommerening & Helmert 2013): every
    /// landmark of the parent without `op` is a landmark of this state (a plan from here, after
    /// `op`, is a plan from the parent, so it uses one of the landmark's operators, and not `op`).
    /// Those keep their costs; LM-cut then runs on the costs they leave and adds its cuts. The
    /// sum is a cost partitioning, hence admissible, and takes a few cuts instead of one per
    /// unit of the estimate. With `via = None`, plain LM-cut.
    pub(crate) fn evaluate_state(
        &mut self,
        rt: &RelaxedTask,
        id: u32,
        words: &[u64],
        via: Option<u32>,
    ) -> Option<u64> {
        self.found.clear();
        let inherited = match (via, self.parent_h) {
            (Some(op), Some(parent_h)) => {
                self.costs.copy_from_slice(&self.parent_costs);
                let mut inherited = parent_h;
                for &l in &self.parent {
                    let members = self.store.members(l);
                    if members.contains(&op) {
                        let c = self.store.cost(l);
                        inherited -= c;
                        for &a in members {
                            self.costs[a as usize] += c;
                        }
                    } else {
                        self.found.push(l);
                    }
                }
                inherited
            }
            _ => {
                self.costs.copy_from_slice(&rt.action_cost);
                0
            }
        };
        // Past the budget, new states keep nothing: their expansion computes them again.
        let keep = self.store.bytes() < self.store_budget;
        let h = self.cut_all(rt, words, inherited, keep);
        if keep {
            if h.is_none() {
                self.found.clear();
            }
            self.store.set_state(id, &self.found);
        }
        h
    }

    /// A lower bound on the value of the successor of the last [`Self::set_parent`] by ground
    /// operator `op`: the costs of the parent's landmarks without `op`, which stay landmarks
    /// there ([`Self::evaluate_state`]). `None` when the parent is a dead end.
    pub(crate) fn inherited(&self, op: u32) -> Option<u64> {
        let mut h = self.parent_h?;
        for &l in &self.parent {
            if self.store.members(l).contains(&op) {
                h -= self.store.cost(l);
            }
        }
        Some(h)
    }

    /// Bytes held by the stored landmarks (they grow with the states evaluated).
    pub(crate) fn bytes(&self) -> u64 {
        self.store.bytes()
    }

    /// Cuts landmarks in `words` under the current `costs` until h_max is 0, adding their costs
    /// to `h`; with `record`, stores each landmark and appends its id to `found`.
    fn cut_all(
        &mut self,
        rt: &RelaxedTask,
        words: &[u64],
        mut h: u64,
        record: bool,
    ) -> Option<u64> {
        let mut first = true;
        let mut cuts = 0u32;
        loop {
            cuts = cuts.wrapping_add(1);
            if cuts.is_multiple_of(CUTS_PER_CLOCK_READ) && self.deadline.passed() {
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
            if record {
                let l = self.store.push_landmark(&self.lowered, cut_cost);
                self.found.push(l);
            }
        }
    }

    /// h_max of the goal (max over goal facts) under the current costs; records justifications.
    fn hmax_run(&mut self, rt: &RelaxedTask, words: &[u64]) -> u64 {
        self.hmax.fill(INF);
        self.unsat.copy_from_slice(&rt.pre_count);
        self.supp.fill(NONE);
        self.justified_head.fill(NONE);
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
                    self.link(ou as u32, f);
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
            // Only the operators f justifies can get cheaper; one may move to another list
            // below, so the next one is read first.
            let mut o = self.justified_head[f as usize];
            while o != NONE {
                let ou = o as usize;
                let next = self.justified_next[ou];
                // f got cheaper: o's largest precondition may now be another, cheaper one.
                let (mut best, mut best_cost) = (f, c);
                for &q in rt.pre_of_op(ou) {
                    let qc = self.hmax[q as usize];
                    if qc > best_cost {
                        best = q;
                        best_cost = qc;
                    }
                }
                if best != f {
                    self.unlink(o, f);
                    self.supp[ou] = best;
                    self.link(o, best);
                }
                let total = best_cost.saturating_add(self.costs[rt.action[ou] as usize]);
                self.reach(rt, ou, total);
                o = next;
            }
        }
        self.goal_hmax(rt)
    }

    /// Puts operator `o` on the list of the operators fact `f` justifies.
    #[inline]
    fn link(&mut self, o: u32, f: u32) {
        let head = self.justified_head[f as usize];
        self.justified_next[o as usize] = head;
        self.justified_prev[o as usize] = NONE;
        if head != NONE {
            self.justified_prev[head as usize] = o;
        }
        self.justified_head[f as usize] = o;
    }

    /// Takes operator `o` off the list of fact `f`.
    #[inline]
    fn unlink(&mut self, o: u32, f: u32) {
        let (prev, next) = (self.justified_prev[o as usize], self.justified_next[o as usize]);
        if prev == NONE {
            self.justified_head[f as usize] = next;
        } else {
            self.justified_next[prev as usize] = next;
        }
        if next != NONE {
            self.justified_prev[next as usize] = prev;
        }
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
            let mut o = self.justified_head[f as usize];
            while o != NONE {
                self.cross(rt, o as usize);
                o = self.justified_next[o as usize];
            }
        }
    }

    #[inline(always)]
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

#[cfg(test)]
mod tests {
    use super::LmCutState;
    use crate::heuristic::additive::{Combine, Exploration, INF};
    use crate::heuristic::relaxed::RelaxedTask;
    use crate::task::{Task, apply_into};
    use crate::{error::Source, ground::ground, parse::parse_pddl};

    fn task(domain: &str, problem: &str) -> Task {
        let d = parse_pddl(&Source::new("domain.pddl", domain)).expect("parses").domain;
        let p = parse_pddl(&Source::new("p.pddl", problem)).expect("parses").problem;
        ground(&d.expect("a domain"), &p.expect("a problem")).expect("grounds").0
    }

    /// The landmarks state `id` stored: their costs sum to `h`, they never charge an operator
    /// more than its cost, and each is a landmark of `words` (without its operators, the goal is
    /// unreachable in the relaxation).
    fn check_stored(lm: &LmCutState, rt: &RelaxedTask, id: u32, words: &[u64], h: u64) {
        let lms = lm.store.of_state(id).expect("stored");
        let mut charged = vec![0u64; rt.action_cost.len()];
        let mut sum = 0;
        let mut ex = Exploration::new(rt);
        for &l in lms {
            sum += lm.store.cost(l);
            let mut costs = rt.action_cost.clone();
            for &a in lm.store.members(l) {
                charged[a as usize] += lm.store.cost(l);
                costs[a as usize] = INF;
            }
            assert_eq!(ex.run(rt, words, &costs, Combine::Max), INF, "state {id}: not a landmark");
        }
        assert_eq!(sum, h, "state {id}: landmark costs");
        for (a, &c) in charged.iter().enumerate() {
            assert!(c <= rt.action_cost[a], "state {id}: operator {a} charged {c}");
        }
    }

    #[test]
    fn inherited_landmarks_stay_landmarks_along_a_walk() {
        let cases = [
            (
                include_str!("../../../domains/logistics/domain.pddl"),
                include_str!("../../../domains/logistics/p01.pddl"),
            ),
            (
                include_str!("../../../domains/transport/domain.pddl"),
                include_str!("../../../domains/transport/p01.pddl"),
            ),
            (
                include_str!("../../../domains/elevators/domain.pddl"),
                include_str!("../../../domains/elevators/p01.pddl"),
            ),
        ];
        for (d, p) in cases {
            let task = task(d, p);
            let rt = RelaxedTask::new(&task);
            let mut lm = LmCutState::new(&rt);
            let mut state = task.initial_state().words().to_vec();
            let mut next = state.clone();
            let h0 = lm.evaluate_state(&rt, 0, &state, None).expect("solvable");
            check_stored(&lm, &rt, 0, &state, h0);
            for step in 1..=40u32 {
                lm.set_parent(&rt, step - 1, &state);
                let applicable: Vec<usize> = (0..task.operators().len())
                    .filter(|&o| task.operators()[o].pre.holds_in(&state))
                    .collect();
                // A fixed walk: no seed needed, every run takes the same steps.
                let op = applicable[(step as usize * 7919) % applicable.len()];
                apply_into(&task, &task.operators()[op], &state, &mut next);
                let h = lm.evaluate_state(&rt, step, &next, Some(op as u32)).expect("no dead ends");
                check_stored(&lm, &rt, step, &next, h);
                std::mem::swap(&mut state, &mut next);
            }
        }
    }

    #[test]
    fn past_the_budget_nothing_is_stored_and_the_parent_is_computed_again() {
        let task = task(
            include_str!("../../../domains/logistics/domain.pddl"),
            include_str!("../../../domains/logistics/p01.pddl"),
        );
        let rt = RelaxedTask::new(&task);
        let init = task.initial_state().words().to_vec();
        let mut lm = LmCutState::new(&rt);
        lm.store_budget = 0;
        let h = lm.evaluate_state(&rt, 0, &init, None);
        assert!(lm.store.of_state(0).is_none());
        // The parent's landmarks are then those of plain LM-cut.
        lm.set_parent(&rt, 0, &init);
        assert_eq!(lm.parent_h, h);
        assert_eq!(lm.parent_h, LmCutState::new(&rt).evaluate(&rt, &init));
        // Computing a parent again replaces the last one's landmarks: the store does not grow.
        let stored = lm.store.num_landmarks();
        lm.set_parent(&rt, 0, &init);
        assert_eq!(lm.store.num_landmarks(), stored);
        assert_eq!(lm.parent_h, h);
    }
}
