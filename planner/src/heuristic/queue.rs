//! The priority queue of the relaxed explorations: buckets while keys stay small (the usual case
//! under unit or small costs), a binary heap beyond.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// Keys above this go to the heap, so large action costs cannot blow up the bucket array.
const MAX_BUCKET_KEY: u64 = 1 << 16;

/// A min-queue of `(key, fact)` with lazy deletion (the caller skips stale entries).
#[derive(Debug, Default)]
pub(crate) struct MinQueue {
    buckets: Vec<Vec<u32>>,
    current: usize,
    /// One past the highest bucket used since the last clear.
    used: usize,
    in_buckets: usize,
    heap: BinaryHeap<Reverse<(u64, u32)>>,
}

impl MinQueue {
    pub(crate) fn clear(&mut self) {
        if self.in_buckets > 0 {
            for b in &mut self.buckets[self.current..self.used] {
                b.clear();
            }
        }
        self.current = 0;
        self.used = 0;
        self.in_buckets = 0;
        self.heap.clear();
    }

    #[inline]
    pub(crate) fn push(&mut self, key: u64, fact: u32) {
        if key < MAX_BUCKET_KEY && self.heap.is_empty() {
            let k = key as usize;
            if k >= self.buckets.len() {
                self.buckets.resize_with(k + 1, Vec::new);
            }
            debug_assert!(k >= self.current);
            self.buckets[k].push(fact);
            self.used = self.used.max(k + 1);
            self.in_buckets += 1;
        } else {
            // Once the heap is in use, every key goes there, so the order stays exact.
            if self.in_buckets > 0 {
                for k in self.current..self.used {
                    for f in std::mem::take(&mut self.buckets[k]) {
                        self.heap.push(Reverse((k as u64, f)));
                    }
                }
                self.in_buckets = 0;
            }
            self.heap.push(Reverse((key, fact)));
        }
    }

    #[inline]
    pub(crate) fn pop(&mut self) -> Option<(u64, u32)> {
        if self.in_buckets > 0 {
            loop {
                if let Some(f) = self.buckets[self.current].pop() {
                    self.in_buckets -= 1;
                    return Some((self.current as u64, f));
                }
                self.current += 1;
            }
        }
        self.heap.pop().map(|Reverse(e)| e)
    }
}
