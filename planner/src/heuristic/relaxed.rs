//! The delete relaxation of a [`Task`], shared by every heuristic.
//!
//! Negative conditions become positive conditions on complement facts ("not p"), which an
//! operator deleting p adds, so negative preconditions and goals inform the heuristics instead of
//! being ignored. Each conditional effect becomes its own relaxed operator (precondition plus
//! effect condition), remembering the ground operator ("action") it came from, so that costs can
//! be charged once per action and preferred operators map back to ground operators.

use crate::task::{FactId, Literals, Task, bit};

/// Marks "no such id".
pub(crate) const NONE: u32 = u32::MAX;

/// A delete-relaxed task in compressed-sparse-row form.
///
/// Axioms are relaxed operators too, free, after the ground operators (action ids from
/// [`RelaxedTask::num_operators`] on), as Fast Downward's relaxation heuristics treat them. A
/// negative condition on a derived fact is dropped (no operator deletes a derived fact, so its
/// complement could never be reached), which keeps the relaxation a relaxation.
#[derive(Debug, Clone)]
pub(crate) struct RelaxedTask {
    /// Facts of the task, then complement facts.
    pub(crate) num_rfacts: usize,
    /// For each task fact with a complement: (task fact, its complement's relaxed id).
    pub(crate) complements: Vec<(u32, u32)>,
    /// Per relaxed operator: its preconditions (`pre_start[o]..pre_start[o+1]` into `pre`).
    pub(crate) pre_start: Vec<u32>,
    pub(crate) pre: Vec<u32>,
    /// Per relaxed operator: its effects.
    pub(crate) eff_start: Vec<u32>,
    pub(crate) eff: Vec<u32>,
    /// The ground operator each relaxed operator comes from (non-decreasing: the relaxed
    /// operators of one ground operator are contiguous).
    pub(crate) action: Vec<u32>,
    /// Per ground operator: its relaxed operators, `action_ops_start[a]..action_ops_start[a+1]`.
    pub(crate) action_ops_start: Vec<u32>,
    /// Per relaxed fact: the relaxed operators it is a precondition of.
    pub(crate) pre_of_start: Vec<u32>,
    pub(crate) pre_of: Vec<u32>,
    /// Per relaxed fact: the relaxed operators that add it.
    pub(crate) ach_start: Vec<u32>,
    pub(crate) ach: Vec<u32>,
    /// Per relaxed operator: its number of preconditions.
    pub(crate) pre_count: Vec<u32>,
    /// Relaxed operators without preconditions.
    pub(crate) no_pre: Vec<u32>,
    /// The relaxed goal.
    pub(crate) goal: Vec<u32>,
    /// Per relaxed fact: whether it is a goal.
    pub(crate) is_goal: Vec<bool>,
    /// Per ground operator, then per axiom (0): its cost.
    pub(crate) action_cost: Vec<u64>,
    /// Number of ground operators: action ids from here on are axioms.
    pub(crate) num_operators: usize,
}

impl RelaxedTask {
    pub(crate) fn new(task: &Task) -> Self {
        let n = task.num_facts();
        // Which facts occur negatively somewhere a relaxed condition is checked.
        let mut needs_comp = vec![false; n];
        let mut mark = |lits: &Literals| {
            for &f in &lits.neg {
                needs_comp[f.index()] = !task.is_derived(f);
            }
        };
        mark(task.goal());
        for o in task.operators() {
            mark(&o.pre);
            for ce in &o.conditional {
                mark(&ce.condition);
            }
        }
        for ax in task.axioms() {
            mark(&ax.body);
        }
        let mut comp_of = vec![NONE; n];
        let mut complements = Vec::new();
        let mut next = n as u32;
        for (f, &needed) in needs_comp.iter().enumerate() {
            if needed {
                comp_of[f] = next;
                complements.push((f as u32, next));
                next += 1;
            }
        }
        let num_rfacts = next as usize;
        let lits = |l: &Literals, out: &mut Vec<u32>| {
            out.extend(l.pos.iter().map(|f| f.0));
            out.extend(l.neg.iter().map(|f| comp_of[f.index()]).filter(|&c| c != NONE));
        };
        let effs = |add: &[FactId], del: &[FactId], out: &mut Vec<u32>| {
            out.extend(add.iter().map(|f| f.0));
            out.extend(del.iter().map(|f| comp_of[f.index()]).filter(|&c| c != NONE));
        };

        let mut rt = RelaxedTask {
            num_rfacts,
            complements,
            pre_start: vec![0],
            pre: Vec::new(),
            eff_start: vec![0],
            eff: Vec::new(),
            action: Vec::new(),
            action_ops_start: Vec::new(),
            pre_of_start: Vec::new(),
            pre_of: Vec::new(),
            ach_start: Vec::new(),
            ach: Vec::new(),
            no_pre: Vec::new(),
            pre_count: Vec::new(),
            goal: Vec::new(),
            is_goal: vec![false; num_rfacts],
            action_cost: task
                .operators()
                .iter()
                .map(|o| o.cost)
                .chain(task.axioms().iter().map(|_| 0))
                .collect(),
            num_operators: task.operators().len(),
        };
        let mut pre_buf = Vec::new();
        let mut eff_buf = Vec::new();
        for (a, o) in task.operators().iter().enumerate() {
            pre_buf.clear();
            lits(&o.pre, &mut pre_buf);
            eff_buf.clear();
            effs(&o.add, &o.del, &mut eff_buf);
            rt.push_op(a as u32, &pre_buf, &eff_buf);
            for ce in &o.conditional {
                let mut cpre = pre_buf.clone();
                lits(&ce.condition, &mut cpre);
                eff_buf.clear();
                effs(&ce.add, &ce.del, &mut eff_buf);
                rt.push_op(a as u32, &cpre, &eff_buf);
            }
        }
        for (i, ax) in task.axioms().iter().enumerate() {
            pre_buf.clear();
            lits(&ax.body, &mut pre_buf);
            rt.push_op((rt.num_operators + i) as u32, &pre_buf, &[ax.head.0]);
        }
        lits(task.goal(), &mut rt.goal);
        rt.goal.sort_unstable();
        rt.goal.dedup();
        for &g in &rt.goal {
            rt.is_goal[g as usize] = true;
        }
        rt.build_indices();
        rt
    }

    fn push_op(&mut self, action: u32, pre: &[u32], eff: &[u32]) {
        let mut eff: Vec<u32> = eff.to_vec();
        eff.sort_unstable();
        eff.dedup();
        let mut pre: Vec<u32> = pre.to_vec();
        pre.sort_unstable();
        pre.dedup();
        // An effect already among the preconditions adds nothing in the relaxation.
        eff.retain(|e| pre.binary_search(e).is_err());
        if eff.is_empty() {
            return;
        }
        self.pre.extend(&pre);
        self.pre_start.push(self.pre.len() as u32);
        self.eff.extend(&eff);
        self.eff_start.push(self.eff.len() as u32);
        self.action.push(action);
    }

    fn build_indices(&mut self) {
        let nf = self.num_rfacts;
        let nops = self.num_ops();
        let pre_lists: Vec<&[u32]> = (0..nops).map(|o| self.pre_of_op(o)).collect();
        let eff_lists: Vec<&[u32]> = (0..nops).map(|o| self.eff_of_op(o)).collect();
        let (ps, pd) = csr(nf, &pre_lists);
        let (as_, ad) = csr(nf, &eff_lists);
        self.pre_of_start = ps;
        self.pre_of = pd;
        self.ach_start = as_;
        self.ach = ad;
        self.pre_count = (0..nops).map(|o| self.pre_start[o + 1] - self.pre_start[o]).collect();
        self.no_pre =
            (0..nops).filter(|&o| self.pre_of_op(o).is_empty()).map(|o| o as u32).collect();
        let nactions = self.action_cost.len();
        let mut start = vec![0u32; nactions + 1];
        for &a in &self.action {
            start[a as usize + 1] += 1;
        }
        for a in 0..nactions {
            start[a + 1] += start[a];
        }
        self.action_ops_start = start;
    }

    pub(crate) fn num_ops(&self) -> usize {
        self.action.len()
    }

    #[inline]
    pub(crate) fn pre_of_op(&self, o: usize) -> &[u32] {
        &self.pre[self.pre_start[o] as usize..self.pre_start[o + 1] as usize]
    }

    #[inline]
    pub(crate) fn eff_of_op(&self, o: usize) -> &[u32] {
        &self.eff[self.eff_start[o] as usize..self.eff_start[o + 1] as usize]
    }

    #[inline]
    pub(crate) fn ops_with_pre(&self, f: usize) -> &[u32] {
        &self.pre_of[self.pre_of_start[f] as usize..self.pre_of_start[f + 1] as usize]
    }

    /// The relaxed operators of ground operator `a`.
    #[inline]
    pub(crate) fn ops_of_action(&self, a: usize) -> std::ops::Range<usize> {
        self.action_ops_start[a] as usize..self.action_ops_start[a + 1] as usize
    }

    #[inline]
    pub(crate) fn achievers(&self, f: usize) -> &[u32] {
        &self.ach[self.ach_start[f] as usize..self.ach_start[f + 1] as usize]
    }

    /// Whether relaxed fact `f` holds in the packed task state `words` (a complement fact holds
    /// when its task fact does not).
    #[inline]
    pub(crate) fn holds(&self, words: &[u64], f: u32) -> bool {
        // Complement ids are allocated in order after the task's facts.
        let first_complement = self.num_rfacts - self.complements.len();
        let fu = f as usize;
        if fu < first_complement {
            bit(words, fu)
        } else {
            !bit(words, self.complements[fu - first_complement].0 as usize)
        }
    }

    /// The task fact behind relaxed fact `f`, and whether `f` is its complement ("not").
    pub(crate) fn task_fact(&self, f: u32) -> (u32, bool) {
        let first_complement = self.num_rfacts - self.complements.len();
        let fu = f as usize;
        if fu < first_complement {
            (f, false)
        } else {
            (self.complements[fu - first_complement].0, true)
        }
    }

    /// Calls `f` with every relaxed fact true in the packed task state `words`.
    #[inline]
    pub(crate) fn for_each_init(&self, words: &[u64], mut f: impl FnMut(u32)) {
        for (w, &word) in words.iter().enumerate() {
            let mut rest = word;
            while rest != 0 {
                let tz = rest.trailing_zeros() as usize;
                rest &= rest - 1;
                f((w * 64 + tz) as u32);
            }
        }
        for &(fact, comp) in &self.complements {
            if !bit(words, fact as usize) {
                f(comp);
            }
        }
    }
}

/// Inverts per-operator fact lists into per-fact operator lists (offsets, data).
fn csr(num_facts: usize, lists: &[&[u32]]) -> (Vec<u32>, Vec<u32>) {
    let mut start = vec![0u32; num_facts + 1];
    for l in lists {
        for &f in *l {
            start[f as usize + 1] += 1;
        }
    }
    for i in 0..num_facts {
        start[i + 1] += start[i];
    }
    let mut fill = start.clone();
    let mut data = vec![0u32; start[num_facts] as usize];
    for (o, l) in lists.iter().enumerate() {
        for &f in *l {
            data[fill[f as usize] as usize] = o as u32;
            fill[f as usize] += 1;
        }
    }
    (start, data)
}
