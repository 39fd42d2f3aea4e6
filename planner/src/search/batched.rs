//! Lazy open lists that hold one entry per *run* of successors instead of one per successor.
//!
//! A lazy search queues every successor of an expanded state under a key computed from that
//! state (its h, plus the successor's g in weighted searches), and takes ties first in, first out.
//! That is (key, parent, operator) order: states are expanded in increasing id order (a new state
//! is registered, then expanded before the next one is), and one state's successors are queued
//! in increasing operator order. So the successors of one
//! parent with one key come out one after the other: they can be stored once, as the parent's
//! operators in an arena, and the list holds (key, parent, offset) for the next one of the run.
//! Taking an entry out advances the offset in place. The order is the per-successor lists'
//! exactly; the memory is 4 bytes per successor and list family instead of 16 per successor and
//! list (the default search's two regular lists share one arena range).

use std::cmp::Reverse;
use std::collections::BinaryHeap;
use std::collections::binary_heap::PeekMut;

use crate::task::OpId;

/// The operator sets one expansion stores, each a contiguous range of the arena.
pub(crate) const SETS: usize = 3;

/// The arena: per expanded state, [`SETS`] sets of operators (each in increasing id order), one
/// after the other.
#[derive(Debug, Default)]
pub(crate) struct Successors {
    ops: Vec<u32>,
    /// Per state id: where its sets start in `ops`, and their lengths (zero for states never
    /// expanded).
    ranges: Vec<(u64, [u32; SETS])>,
}

impl Successors {
    /// Starts the sets of state `parent` at the end of the arena.
    pub(crate) fn begin(&mut self, parent: u32) {
        let p = parent as usize;
        if self.ranges.len() <= p {
            self.ranges.resize(p + 1, (0, [0; SETS]));
        }
        self.ranges[p] = (self.ops.len() as u64, [0; SETS]);
    }

    /// Appends `op` to set `set` of `parent`, begun last; sets are filled in increasing order.
    pub(crate) fn push(&mut self, parent: u32, set: usize, op: OpId) {
        self.ops.push(op.0);
        self.ranges[parent as usize].1[set] += 1;
    }

    /// The operators of set `set` of `parent`.
    pub(crate) fn get(&self, parent: u32, set: usize) -> &[u32] {
        let Some((start, lens)) = self.ranges.get(parent as usize) else {
            return &[];
        };
        let from = *start as usize + lens[..set].iter().map(|&n| n as usize).sum::<usize>();
        &self.ops[from..from + lens[set] as usize]
    }

    pub(crate) fn bytes(&self) -> u64 {
        (self.ops.capacity() * 4
            + self.ranges.capacity() * std::mem::size_of::<(u64, [u32; SETS])>()) as u64
    }
}

/// One open list over set `set` of the arena: entries (key, parent, offset of the run's next
/// operator).
#[derive(Debug)]
pub(crate) struct BatchedList {
    set: usize,
    heap: BinaryHeap<Reverse<(u64, u32, u32)>>,
}

impl BatchedList {
    pub(crate) fn new(set: usize) -> Self {
        Self { set, heap: BinaryHeap::new() }
    }

    pub(crate) fn is_empty(&self) -> bool {
        self.heap.is_empty()
    }

    /// Queues the successors of `parent` in its set: a run starts at the first operator and
    /// wherever `same_run` says two neighbours' keys differ (only in weighted searches, between
    /// operators of different costs); `key` gives a run's key from its first operator.
    pub(crate) fn push_all(
        &mut self,
        arena: &Successors,
        parent: u32,
        same_run: impl Fn(OpId, OpId) -> bool,
        key: impl Fn(OpId) -> u64,
    ) {
        let ops = arena.get(parent, self.set);
        for (i, &op) in ops.iter().enumerate() {
            if i == 0 || !same_run(OpId(ops[i - 1]), OpId(op)) {
                self.heap.push(Reverse((key(OpId(op)), parent, i as u32)));
            }
        }
    }

    /// Takes out the next (parent, operator); `same_run` must be the one given to `push_all`.
    pub(crate) fn pop(
        &mut self,
        arena: &Successors,
        same_run: impl Fn(OpId, OpId) -> bool,
    ) -> Option<(u32, u32)> {
        let mut top = self.heap.peek_mut()?;
        let Reverse((k, parent, offset)) = *top;
        let ops = arena.get(parent, self.set);
        let op = ops[offset as usize];
        let next = offset as usize + 1;
        if next < ops.len() && same_run(OpId(op), OpId(ops[next])) {
            // Still the smallest entry's run: the entry moves on in place (and sifts down).
            *top = Reverse((k, parent, next as u32));
        } else {
            PeekMut::pop(top);
        }
        Some((parent, op))
    }

    pub(crate) fn bytes(&self) -> u64 {
        (self.heap.capacity() * std::mem::size_of::<Reverse<(u64, u32, u32)>>()) as u64
    }
}

#[cfg(test)]
mod tests {
    use std::cmp::Reverse;
    use std::collections::BinaryHeap;

    use super::{BatchedList, Successors};
    use crate::task::OpId;

    /// Expansions in increasing parent order, each queueing its operators with keys from a
    /// per-operator cost (runs split where costs differ), pops in between: the batched list
    /// gives exactly the (key, parent, operator) order of one entry per successor.
    #[test]
    fn runs_come_out_in_the_per_successor_order() {
        let cost = |op: OpId| [1u64, 1, 2, 1, 3, 3][op.index() % 6];
        let mut arena = Successors::default();
        let mut batched = BatchedList::new(0);
        let mut plain: BinaryHeap<Reverse<(u64, u32, u32)>> = BinaryHeap::new();
        let same_run = |a: OpId, b: OpId| cost(a) == cost(b);
        let mut out = (Vec::new(), Vec::new());
        for parent in 0..40u32 {
            let h = u64::from((parent * 7) % 5);
            let ops: Vec<u32> = (0..12).filter(|o| (o + parent) % 3 != 0).collect();
            arena.begin(parent);
            for &o in &ops {
                arena.push(parent, 0, OpId(o));
                plain.push(Reverse((h + cost(OpId(o)), parent, o)));
            }
            batched.push_all(&arena, parent, same_run, |op| h + cost(op));
            for _ in 0..(parent % 4) * 3 {
                out.0.push(batched.pop(&arena, same_run));
                out.1.push(plain.pop().map(|Reverse((_, p, o))| (p, o)));
            }
        }
        while !plain.is_empty() {
            out.0.push(batched.pop(&arena, same_run));
            out.1.push(plain.pop().map(|Reverse((_, p, o))| (p, o)));
        }
        assert!(batched.is_empty());
        assert_eq!(out.0, out.1);
        assert!(out.0.len() > 300);
    }
}
