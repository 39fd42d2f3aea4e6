//! Type-based exploration (Xie, Müller, Holte, AAAI 2014): an open list that ignores how good
//! its entries look and picks them by *type* instead, for the alternation of a greedy search.
//!
//! Entries are grouped into buckets by their type, here (h of the parent, g of the successor);
//! taking one out picks a bucket uniformly at random, then an entry of it at random. As in
//! [`super::batched`], one expansion's successors of one type are stored once, as a run of
//! offsets into the parent's operators (12 bytes per run instead of 8 per successor, which
//! doubled the default search's memory on logistics); the random entry is the next successor of
//! a random run, so within a bucket each parent, rather than each successor, is equally likely.
//! A greedy search whose heuristic is blind to some dead ends (childsnack's resource counts, which
//! the delete relaxation cannot see) keeps expanding the plateau below the dead end it entered
//! first; h-ordered lists never go back up. The type-based list spreads a share of the picks
//! over every (h, g) region seen so far, shallow ones included, so some are taken from before the
//! wrong commitment.
//!
//! The generator (SplitMix64, written out here so no library version can change its stream) is
//! seeded with a constant, and buckets are kept in an order that depends only on the pushes and
//! pops, so the same task gives the same picks (and plan) on every machine.

use std::collections::HashMap;

/// The seed of every type-based list (any constant: determinism is what matters).
const SEED: u64 = 0x7970_652d_6261_7365;

/// A type: (h of the parent, g of the successor).
type Type = (u64, u64);

/// The open list: buckets of runs by type.
#[derive(Debug)]
pub(crate) struct TypeBasedList {
    /// The non-empty buckets, in the order they were (last) created.
    buckets: Vec<Bucket>,
    /// Where each type's bucket is in `buckets`.
    index: HashMap<Type, usize>,
    /// The type and bucket of the last push: one expansion's successors mostly share a type, so
    /// most pushes skip the hash lookup.
    last: Option<(Type, usize)>,
    len: usize,
    rng: SplitMix64,
}

#[derive(Debug)]
struct Bucket {
    key: Type,
    /// Runs (parent, next offset, end offset): the offsets `next..end` of the parent's
    /// operators are still queued.
    runs: Vec<(u32, u32, u32)>,
}

impl Default for TypeBasedList {
    fn default() -> Self {
        Self::new()
    }
}

impl TypeBasedList {
    pub(crate) fn new() -> Self {
        Self {
            buckets: Vec::new(),
            index: HashMap::new(),
            last: None,
            len: 0,
            rng: SplitMix64(SEED),
        }
    }

    pub(crate) fn is_empty(&self) -> bool {
        self.len == 0
    }

    #[cfg(test)]
    pub(crate) fn len(&self) -> usize {
        self.len
    }

    /// Queues the successors of `parent` by its operators at offsets `from..to` (none if empty),
    /// all of type `key`.
    pub(crate) fn push_run(&mut self, key: Type, parent: u32, from: u32, to: u32) {
        if from >= to {
            return;
        }
        let at = match self.last {
            Some((k, at)) if k == key => at,
            _ => {
                let at = *self.index.entry(key).or_insert_with(|| {
                    self.buckets.push(Bucket { key, runs: Vec::new() });
                    self.buckets.len() - 1
                });
                self.last = Some((key, at));
                at
            }
        };
        self.buckets[at].runs.push((parent, from, to));
        self.len += (to - from) as usize;
    }

    /// Takes out the next entry of a random run of a random bucket: (parent, offset of the
    /// operator among the parent's).
    pub(crate) fn pop(&mut self) -> Option<(u32, u32)> {
        if self.buckets.is_empty() {
            return None;
        }
        let b = self.rng.below(self.buckets.len());
        let bucket = &mut self.buckets[b];
        let r = self.rng.below(bucket.runs.len());
        let run = &mut bucket.runs[r];
        let entry = (run.0, run.1);
        run.1 += 1;
        if run.1 == run.2 {
            bucket.runs.swap_remove(r);
        }
        self.len -= 1;
        if bucket.runs.is_empty() {
            let key = bucket.key;
            self.index.remove(&key);
            self.buckets.swap_remove(b);
            self.last = None;
            if let Some(moved) = self.buckets.get(b) {
                self.index.insert(moved.key, b);
            }
        }
        Some(entry)
    }

    /// Estimated bytes held.
    pub(crate) fn bytes(&self) -> u64 {
        let entries: usize = self.buckets.iter().map(|b| b.runs.capacity() * 12).sum();
        let buckets = self.buckets.capacity() * std::mem::size_of::<Bucket>();
        // A hash map entry: the key, the index and about one control byte.
        let index = self.index.capacity() * (std::mem::size_of::<(Type, usize)>() + 1);
        (entries + buckets + index) as u64
    }
}

/// Steele, Lea and Flood's SplitMix64 (2014): a 64-bit state, one multiply-xorshift output.
#[derive(Debug)]
struct SplitMix64(u64);

impl SplitMix64 {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// A number in `0..n` (`n > 0`), by Lemire's multiply-shift (bias below 2^-32 here).
    fn below(&mut self, n: usize) -> usize {
        ((u128::from(self.next()) * n as u128) >> 64) as usize
    }
}

#[cfg(test)]
mod tests {
    use super::TypeBasedList;

    fn fill(list: &mut TypeBasedList) {
        for parent in 0..50u32 {
            let key = |i: u32| (u64::from(parent % 5), u64::from(parent / 3 + i));
            list.push_run(key(0), parent, 0, parent % 7);
            list.push_run(key(1), parent, parent % 7, parent % 11 + 7);
        }
    }

    /// Two lists filled alike give the same entries in the same order, every entry exactly once.
    #[test]
    fn pops_are_deterministic_and_complete() {
        let (mut a, mut b) = (TypeBasedList::new(), TypeBasedList::new());
        fill(&mut a);
        fill(&mut b);
        let n = a.len();
        let order_a: Vec<_> = std::iter::from_fn(|| a.pop()).collect();
        let order_b: Vec<_> = std::iter::from_fn(|| b.pop()).collect();
        assert_eq!(order_a, order_b);
        assert_eq!(order_a.len(), n);
        let mut sorted = order_a.clone();
        sorted.sort_unstable();
        sorted.dedup();
        assert_eq!(sorted.len(), n);
        assert!(a.is_empty() && a.pop().is_none());
    }

    /// A bucket with one entry is picked as often as a bucket with thousands: the type, not the
    /// number of entries, decides.
    #[test]
    fn buckets_are_picked_uniformly() {
        let mut list = TypeBasedList::new();
        list.push_run((0, 0), 0, 0, 1);
        for parent in 1..1000 {
            list.push_run((1, 1), parent, 0, 3);
        }
        let rare_at = std::iter::from_fn(|| list.pop()).position(|(p, _)| p == 0);
        // Uniform over two buckets: the lone entry comes out within the first few picks.
        assert!(rare_at.is_some_and(|i| i < 20), "{rare_at:?}");
    }
}
