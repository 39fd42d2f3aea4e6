//! Landmark extraction by back-chaining over the delete relaxation, as LAMA's RHW landmarks do
//! (Richter, Helmert & Westphal 2008; Zhu & Givan 2003 for the shared preconditions):
//!
//! Every goal is a landmark. For a landmark `L` that does not hold initially, explore the
//! relaxed task from the initial state without the operators that achieve `L`: the achievers
//! of `L` whose preconditions are reachable then are its *first achievers*, one of which every
//! plan applies to reach `L` for the first time. A fact every first achiever needs is a
//! landmark ordered greedy-necessarily before `L`; when every first achiever needs some fact of
//! one predicate, but not the same one, the (at most [`MAX_DISJUNCTION`]) facts form a
//! disjunctive landmark ordered before `L`. New landmarks are back-chained from in turn, first
//! found first.

use std::collections::{BTreeMap, VecDeque};

use super::graph::LandmarkGraph;
use crate::heuristic::relaxed::RelaxedTask;
use crate::task::{FactId, Task};

/// Disjunctive landmarks with more facts than this are dropped (LAMA's bound): larger ones tell
/// the heuristic little and cost a check of every fact on every state.
pub(crate) const MAX_DISJUNCTION: usize = 4;

/// The landmarks of `task` from `init` over its relaxation `rt`. Stops back-chaining when
/// `out_of_time` says so, keeping the landmarks found until then (each one is still a landmark).
pub(crate) fn extract(
    task: &Task,
    rt: &RelaxedTask,
    init: &[u64],
    out_of_time: &mut dyn FnMut() -> bool,
) -> LandmarkGraph {
    let mut graph = LandmarkGraph::default();
    let mut queue: VecDeque<u32> = VecDeque::new();
    for &f in &rt.goal {
        let (id, _) = graph.add(vec![f], true);
        queue.push_back(id);
    }
    let mut explore = Exploration::new(rt);
    let mut count = vec![0u32; rt.num_rfacts];
    let mut first: Vec<u32> = Vec::new();
    let mut shared: Vec<u32> = Vec::new();
    while let Some(l) = queue.pop_front() {
        if out_of_time() {
            break;
        }
        let facts = graph.facts[l as usize].clone();
        if facts.iter().any(|&f| rt.holds(init, f)) {
            continue;
        }
        explore.run(rt, init, &facts);
        first.clear();
        for &f in &facts {
            first.extend(rt.achievers(f as usize).iter().filter(|&&o| explore.enabled(o)));
        }
        first.sort_unstable();
        first.dedup();
        if first.is_empty() {
            continue; // unreachable: the heuristic will see a dead end
        }
        shared_preconditions(rt, &first, &mut count, &mut shared);
        for &p in &shared {
            let (id, new) = graph.add(vec![p], false);
            graph.order(id, l);
            if new {
                queue.push_back(id);
            }
        }
        for disjunction in disjunctions(task, rt, &first, &shared) {
            if disjunction.iter().any(|&f| rt.holds(init, f) || graph.fact_landmark(f).is_some()) {
                continue; // true already, or overlapping a fact landmark: no information
            }
            let (id, new) = graph.add(disjunction, false);
            graph.order(id, l);
            if new {
                queue.push_back(id);
            }
        }
    }
    graph
}

/// The preconditions shared by every relaxed operator in `ops` (non-empty), into `out` in the
/// first operator's order. `count` is all zeros before and after.
fn shared_preconditions(rt: &RelaxedTask, ops: &[u32], count: &mut [u32], out: &mut Vec<u32>) {
    out.clear();
    for &o in ops {
        for &p in rt.pre_of_op(o as usize) {
            count[p as usize] += 1;
        }
    }
    let n = ops.len() as u32;
    out.extend(rt.pre_of_op(ops[0] as usize).iter().filter(|&&p| count[p as usize] == n));
    for &o in ops {
        for &p in rt.pre_of_op(o as usize) {
            count[p as usize] = 0;
        }
    }
}

/// Disjunctive landmarks for `ops` (the first achievers): per predicate (and polarity) that
/// occurs in every operator's precondition outside `shared`, the facts of it they need, when
/// there are 2 to [`MAX_DISJUNCTION`] of them. In predicate order, facts sorted.
fn disjunctions(task: &Task, rt: &RelaxedTask, ops: &[u32], shared: &[u32]) -> Vec<Vec<u32>> {
    // (predicate, negated) -> (last operator counted, operators counted, facts)
    let mut groups: BTreeMap<(&str, bool), (usize, usize, Vec<u32>)> = BTreeMap::new();
    for (i, &o) in ops.iter().enumerate() {
        for &p in rt.pre_of_op(o as usize) {
            if shared.contains(&p) {
                continue;
            }
            let (t, negated) = rt.task_fact(p);
            let key = (task.atom(FactId(t)).predicate.as_str(), negated);
            let entry = groups.entry(key).or_insert((usize::MAX, 0, Vec::new()));
            if entry.0 != i {
                entry.0 = i;
                entry.1 += 1;
            }
            entry.2.push(p);
        }
    }
    groups
        .into_values()
        .filter(|(_, n, _)| *n == ops.len())
        .filter_map(|(_, _, mut facts)| {
            facts.sort_unstable();
            facts.dedup();
            (facts.len() >= 2 && facts.len() <= MAX_DISJUNCTION).then_some(facts)
        })
        .collect()
}

/// Relaxed reachability from the initial state without the achievers of some facts.
struct Exploration {
    reached: Vec<bool>,
    unsat: Vec<u32>,
    excluded: Vec<bool>,
    stack: Vec<u32>,
}

impl Exploration {
    fn new(rt: &RelaxedTask) -> Self {
        Self {
            reached: vec![false; rt.num_rfacts],
            unsat: vec![0; rt.num_ops()],
            excluded: vec![false; rt.num_ops()],
            stack: Vec::new(),
        }
    }

    /// Whether every precondition of relaxed operator `o` was reached by the last run.
    fn enabled(&self, o: u32) -> bool {
        self.unsat[o as usize] == 0
    }

    /// Explores from `init` with no operator that adds a fact of `without`.
    fn run(&mut self, rt: &RelaxedTask, init: &[u64], without: &[u32]) {
        for &f in without {
            for &o in rt.achievers(f as usize) {
                self.excluded[o as usize] = true;
            }
        }
        self.reached.fill(false);
        self.unsat.copy_from_slice(&rt.pre_count);
        self.stack.clear();
        {
            let (reached, stack) = (&mut self.reached, &mut self.stack);
            rt.for_each_init(init, |f| {
                reached[f as usize] = true;
                stack.push(f);
            });
        }
        for &o in &rt.no_pre {
            self.fire(rt, o as usize);
        }
        while let Some(f) = self.stack.pop() {
            for &o in rt.ops_with_pre(f as usize) {
                let ou = o as usize;
                self.unsat[ou] -= 1;
                if self.unsat[ou] == 0 {
                    self.fire(rt, ou);
                }
            }
        }
        for &f in without {
            for &o in rt.achievers(f as usize) {
                self.excluded[o as usize] = false;
            }
        }
    }

    fn fire(&mut self, rt: &RelaxedTask, o: usize) {
        if self.excluded[o] {
            return;
        }
        for &e in rt.eff_of_op(o) {
            if !self.reached[e as usize] {
                self.reached[e as usize] = true;
                self.stack.push(e);
            }
        }
    }
}
