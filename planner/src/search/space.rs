//! The search space every search shares: the state registry with per-state nodes (parent,
//! operator, g), the successor generator, the counters, the limit checker and the buffers of
//! one expansion. Each search keeps only its open list and its order of expansion.

use std::time::Instant;

use super::registry::Registry;
use super::successors::SuccessorGenerator;
use super::symmetry::Symmetry;
use super::{Nodes, exhausted, solved};
use crate::limits::{LimitChecker, LimitHit, Limits};
use crate::plan::{SearchOutcome, SearchResult, SearchStats};
use crate::task::{OpId, Task, apply_into, words_for};

#[derive(Debug)]
pub(crate) struct Space {
    pub(crate) registry: Registry,
    pub(crate) nodes: Nodes,
    pub(crate) stats: SearchStats,
    checker: LimitChecker,
    succ: SuccessorGenerator,
    /// Interchangeable objects: an expansion keeps one of each set of symmetric successors.
    symmetry: Symmetry,
    /// The operators applicable in the state last expanded.
    pub(crate) applicable: Vec<OpId>,
    /// The state last expanded, and the successor last generated.
    pub(crate) state: Vec<u64>,
    pub(crate) buf: Vec<u64>,
    /// Whether the cost bound cut off some successor (then exhaustion proves nothing).
    pub(crate) pruned: bool,
    /// With [`Space::keep_one_per_orbit`]: the symmetric image of every registered state, ids
    /// parallel to `registry`'s, and the scratch image.
    images: Option<Registry>,
    image: Vec<u64>,
}

impl Space {
    /// The space holding only the initial state, id 0, without a parent.
    pub(crate) fn new(task: &Task, limits: &Limits, start: Instant) -> Self {
        let words = words_for(task.num_facts());
        let mut registry = Registry::new(words);
        registry.insert(task.initial_state().words());
        let mut nodes = Nodes::default();
        nodes.push(Nodes::NO_PARENT, 0, 0);
        let checker = LimitChecker::new(limits, start);
        let symmetry = Symmetry::new(task, checker.deadline());
        Self {
            registry,
            nodes,
            stats: SearchStats::default(),
            checker,
            succ: SuccessorGenerator::new(task),
            symmetry,
            applicable: Vec::new(),
            state: vec![0; words],
            buf: vec![0; words],
            pruned: false,
            images: None,
            image: vec![0; words],
        }
    }

    /// Makes [`Space::open_lazy`] drop a successor symmetric to a state already registered (by
    /// interchangeable objects: [`Symmetry::canonical`]), for searches that never reopen a
    /// state, where the first of two symmetric states serves as well as the second.
    pub(crate) fn keep_one_per_orbit(&mut self, task: &Task) {
        if self.symmetry.is_trivial() {
            return;
        }
        let mut images = Registry::new(self.image.len());
        self.symmetry.canonical(task.initial_state().words(), &mut self.image);
        images.insert(&self.image);
        self.images = Some(images);
    }

    /// The id of the initial state.
    pub(crate) const ROOT: u32 = 0;

    /// Bytes held by the registry and the nodes (the searches add their open lists).
    fn bytes(&self) -> u64 {
        self.registry.bytes() + self.nodes.bytes() + self.images.as_ref().map_or(0, Registry::bytes)
    }

    /// Checks the time and memory bounds every few calls; `extra` gives the bytes the search
    /// holds besides the space (its open lists).
    pub(crate) fn check(&mut self, extra: impl FnOnce() -> u64) -> Option<LimitHit> {
        let (registry, nodes, images) = (&self.registry, &self.nodes, &self.images);
        self.checker.check(|| {
            registry.bytes() + nodes.bytes() + images.as_ref().map_or(0, Registry::bytes) + extra()
        })
    }

    /// Whether the deadline has passed (a clock read on every call; see
    /// [`LimitChecker::deadline_passed`]).
    pub(crate) fn out_of_time(&self) -> bool {
        self.checker.deadline_passed()
    }

    /// The deadline of the time bound (for heuristics that check it themselves).
    pub(crate) fn deadline(&self) -> crate::limits::Deadline {
        self.checker.deadline()
    }

    /// Loads state `id` into `state` and its applicable operators into `applicable`, less those
    /// leading to successors symmetric to an earlier one's ([`Symmetry::prune`]).
    pub(crate) fn expand(&mut self, task: &Task, id: u32) {
        self.state.copy_from_slice(self.registry.get(id));
        self.succ.applicable(task, &self.state, &mut self.applicable);
        if !self.symmetry.is_trivial() {
            let pruned = self.symmetry.prune(&self.state, &mut self.applicable);
            self.stats.symmetric_pruned += pruned as u64;
        }
    }

    /// Generates the successor of `state` by `op`, reached with cost `g` so far, into `buf` and
    /// registers it: (its id, whether it is new, its g). `None` when it is not cheaper than
    /// `bound` (and then `pruned` is set).
    pub(crate) fn generate(
        &mut self,
        task: &Task,
        op: OpId,
        g: u64,
        bound: Option<u64>,
    ) -> Option<(u32, bool, u64)> {
        let o = task.operator(op);
        let new_g = g.saturating_add(o.cost);
        if bound.is_some_and(|b| new_g >= b) {
            self.pruned = true;
            return None;
        }
        apply_into(task, o, &self.state, &mut self.buf);
        self.stats.generated += 1;
        let (sid, is_new) = self.registry.insert(&self.buf);
        Some((sid, is_new, new_g))
    }

    /// Whether a lazy search may queue the entry (state `g` away, operator `op`): not when it
    /// would reach `bound` (then `pruned` is set). Counts the entry as generated.
    pub(crate) fn admit_lazy(&mut self, task: &Task, op: OpId, g: u64, bound: Option<u64>) -> bool {
        let cost = task.operator(op).cost;
        if bound.is_some_and(|b| g.saturating_add(cost) >= b) {
            self.pruned = true;
            return false;
        }
        self.stats.generated += 1;
        true
    }

    /// A lazy search's entry taken out: generates the successor of `parent` by `op` into `buf`
    /// and, when it is new, registers it with its node and returns its id.
    pub(crate) fn open_lazy(&mut self, task: &Task, parent: u32, op: u32) -> Option<u32> {
        let o = &task.operators[op as usize];
        apply_into(task, o, self.registry.get(parent), &mut self.buf);
        if let Some(images) = &mut self.images {
            // A state's image is a function of the state, so a new image is a new state; a known
            // state needs no image.
            if self.registry.contains(&self.buf) {
                return None;
            }
            self.symmetry.canonical(&self.buf, &mut self.image);
            if !images.insert(&self.image).1 {
                return None;
            }
        }
        let (id, is_new) = self.registry.insert(&self.buf);
        if !is_new {
            return None;
        }
        let g = self.nodes.g[parent as usize] + o.cost;
        self.nodes.push(parent, op, g);
        Some(id)
    }

    /// The solved outcome for the path to `id`.
    pub(crate) fn solved(&self, task: &Task, id: u32) -> SearchOutcome {
        solved(task, &self.nodes, id)
    }

    /// The outcome of running out of states: a proof, unless the bound cut some off.
    pub(crate) fn exhausted(&self) -> SearchOutcome {
        exhausted(self.pruned)
    }

    /// The result; the space's bytes plus `extra` (the open lists) are its peak memory.
    pub(crate) fn finish(self, outcome: SearchOutcome, extra: u64) -> SearchResult {
        let bytes = self.bytes() + extra;
        let mut stats = self.stats;
        stats.registered = self.registry.len() as u64;
        stats.peak_memory_bytes = stats.peak_memory_bytes.max(bytes);
        SearchResult { outcome, stats }
    }
}
