//! h_add, h_max and h_FF: one generalised Dijkstra over the delete relaxation, combining
//! precondition costs by sum (h_add, h_FF's best supporters) or maximum (h_max). h_FF then
//! extracts a relaxed plan from the best supporters and returns its cost, and its operators that
//! are applicable in the state as preferred operators.

use super::queue::MinQueue;
use super::relaxed::{NONE, RelaxedTask};
use crate::task::OpId;

/// Infinite cost: unreachable.
pub(crate) const INF: u64 = u64::MAX;

/// How precondition costs combine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Combine {
    Sum,
    Max,
}

/// Buffers of one exploration, reused across evaluations.
#[derive(Debug)]
pub(crate) struct Exploration {
    pub(crate) cost: Vec<u64>,
    /// The relaxed operator that reached each fact at its cost (`NONE` for initial facts).
    pub(crate) supporter: Vec<u32>,
    unsat: Vec<u32>,
    acc: Vec<u64>,
    queue: MinQueue,
    /// `stamp[f] == epoch` when f holds in the evaluated state.
    in_init: Vec<u32>,
    epoch: u32,
}

impl Exploration {
    pub(crate) fn new(rt: &RelaxedTask) -> Self {
        Self {
            cost: vec![INF; rt.num_rfacts],
            supporter: vec![NONE; rt.num_rfacts],
            unsat: vec![0; rt.num_ops()],
            acc: vec![0; rt.num_ops()],
            queue: MinQueue::default(),
            in_init: vec![0; rt.num_rfacts],
            epoch: 0,
        }
    }

    #[inline]
    pub(crate) fn holds_initially(&self, f: u32) -> bool {
        self.in_init[f as usize] == self.epoch
    }

    /// Explores from the packed state `words` with per-action costs `action_cost`. Returns the
    /// combined goal cost (INF when some goal fact is unreachable). Stops once every goal fact is
    /// settled, so costs of facts beyond are not final.
    pub(crate) fn run(
        &mut self,
        rt: &RelaxedTask,
        words: &[u64],
        action_cost: &[u64],
        combine: Combine,
    ) -> u64 {
        self.cost.fill(INF);
        self.supporter.fill(NONE);
        self.unsat.copy_from_slice(&rt.pre_count);
        self.acc.fill(0);
        self.epoch = self.epoch.wrapping_add(1);
        if self.epoch == 0 {
            self.in_init.fill(u32::MAX);
            self.epoch = 1;
        }
        self.queue.clear();
        let epoch = self.epoch;
        {
            let (cost, in_init, queue) = (&mut self.cost, &mut self.in_init, &mut self.queue);
            rt.for_each_init(words, |f| {
                cost[f as usize] = 0;
                in_init[f as usize] = epoch;
                queue.push(0, f);
            });
        }
        for &o in &rt.no_pre {
            let c = action_cost[rt.action[o as usize] as usize];
            self.reach_effects(rt, o as usize, c);
        }
        if rt.goal.is_empty() {
            return 0;
        }
        match combine {
            Combine::Sum => self.dijkstra::<true>(rt, action_cost),
            Combine::Max => self.dijkstra::<false>(rt, action_cost),
        }
        let mut h = 0u64;
        for &g in &rt.goal {
            let c = self.cost[g as usize];
            if c == INF {
                return INF;
            }
            h = match combine {
                Combine::Sum => h.saturating_add(c),
                Combine::Max => h.max(c),
            };
        }
        h
    }

    /// The main loop, with the buffers borrowed as plain slices so the compiler keeps them in
    /// registers (this loop is where the satisficing planner spends its time).
    fn dijkstra<const SUM: bool>(&mut self, rt: &RelaxedTask, action_cost: &[u64]) {
        let Self { cost, supporter, unsat, acc, queue, .. } = self;
        let (cost, supporter, unsat, acc) =
            (&mut cost[..], &mut supporter[..], &mut unsat[..], &mut acc[..]);
        let (pre_of_start, pre_of) = (&rt.pre_of_start[..], &rt.pre_of[..]);
        let (eff_start, eff) = (&rt.eff_start[..], &rt.eff[..]);
        let (action, is_goal) = (&rt.action[..], &rt.is_goal[..]);
        let mut goals_left = rt.goal.len();
        while let Some((c, f)) = queue.pop() {
            let fu = f as usize;
            if c > cost[fu] {
                continue;
            }
            if is_goal[fu] {
                goals_left -= 1;
                if goals_left == 0 {
                    break;
                }
            }
            for &o in &pre_of[pre_of_start[fu] as usize..pre_of_start[fu + 1] as usize] {
                let ou = o as usize;
                let a = if SUM { acc[ou].saturating_add(c) } else { acc[ou].max(c) };
                acc[ou] = a;
                unsat[ou] -= 1;
                if unsat[ou] == 0 {
                    let total = a.saturating_add(action_cost[action[ou] as usize]);
                    for &e in &eff[eff_start[ou] as usize..eff_start[ou + 1] as usize] {
                        let eu = e as usize;
                        if total < cost[eu] {
                            cost[eu] = total;
                            supporter[eu] = o;
                            queue.push(total, e);
                        }
                    }
                }
            }
        }
    }

    #[inline]
    fn reach_effects(&mut self, rt: &RelaxedTask, o: usize, total: u64) {
        for &e in rt.eff_of_op(o) {
            let eu = e as usize;
            if total < self.cost[eu] {
                self.cost[eu] = total;
                self.supporter[eu] = o as u32;
                self.queue.push(total, e);
            }
        }
    }
}

/// h_FF: the cost of a relaxed plan built from h_add's best supporters.
#[derive(Debug)]
pub(crate) struct FfState {
    exploration: Exploration,
    marked_fact: Vec<u32>,
    marked_action: Vec<u32>,
    epoch: u32,
    stack: Vec<u32>,
}

impl FfState {
    pub(crate) fn new(rt: &RelaxedTask) -> Self {
        Self {
            exploration: Exploration::new(rt),
            marked_fact: vec![0; rt.num_rfacts],
            marked_action: vec![0; rt.action_cost.len()],
            epoch: 0,
            stack: Vec::new(),
        }
    }

    /// The relaxed plan's cost (sum over its distinct ground operators of `action_cost`), or
    /// `None` for a dead end. Fills `preferred` with the relaxed plan's operators applicable in
    /// the state, in increasing id order.
    pub(crate) fn evaluate(
        &mut self,
        rt: &RelaxedTask,
        words: &[u64],
        action_cost: &[u64],
        preferred: Option<&mut Vec<OpId>>,
    ) -> Option<u64> {
        if self.exploration.run(rt, words, action_cost, Combine::Sum) == INF {
            return None;
        }
        self.epoch = self.epoch.wrapping_add(1);
        if self.epoch == 0 {
            self.marked_fact.fill(u32::MAX);
            self.marked_action.fill(u32::MAX);
            self.epoch = 1;
        }
        let epoch = self.epoch;
        let mut h = 0u64;
        let mut pref = preferred;
        if let Some(p) = pref.as_deref_mut() {
            p.clear();
        }
        self.stack.clear();
        self.stack.extend_from_slice(&rt.goal);
        while let Some(f) = self.stack.pop() {
            let fu = f as usize;
            if self.marked_fact[fu] == epoch {
                continue;
            }
            self.marked_fact[fu] = epoch;
            let o = self.exploration.supporter[fu];
            if o == NONE {
                continue; // holds in the state
            }
            let ou = o as usize;
            let a = rt.action[ou] as usize;
            if self.marked_action[a] != epoch {
                self.marked_action[a] = epoch;
                h = h.saturating_add(action_cost[a]);
            }
            let pre = rt.pre_of_op(ou);
            if let Some(p) = pref.as_deref_mut()
                && a < rt.num_operators
                && pre.iter().all(|&q| self.exploration.holds_initially(q))
            {
                p.push(OpId(a as u32));
            }
            self.stack.extend_from_slice(pre);
        }
        if let Some(p) = pref {
            p.sort_unstable();
            p.dedup();
        }
        Some(h)
    }
}
