//! The successor generator: operators indexed by one of their positive preconditions (the one
//! shared by the fewest operators), so finding the applicable operators of a state only looks at
//! operators whose key fact holds.

use crate::task::{OpId, Task, ones};

/// Applicable-operator lookup for one task.
#[derive(Debug)]
pub(crate) struct SuccessorGenerator {
    start: Vec<u32>,
    ops: Vec<u32>,
    always: Vec<u32>,
}

impl SuccessorGenerator {
    pub(crate) fn new(task: &Task) -> Self {
        let n = task.num_facts();
        let mut occurrences = vec![0u32; n];
        for o in task.operators() {
            for f in &o.pre.pos {
                occurrences[f.index()] += 1;
            }
        }
        let mut key = Vec::with_capacity(task.operators().len());
        let mut always = Vec::new();
        for (i, o) in task.operators().iter().enumerate() {
            match o.pre.pos.iter().min_by_key(|f| (occurrences[f.index()], f.0)) {
                Some(f) => key.push(f.0),
                None => {
                    key.push(u32::MAX);
                    always.push(i as u32);
                }
            }
        }
        let mut start = vec![0u32; n + 1];
        for &k in &key {
            if k != u32::MAX {
                start[k as usize + 1] += 1;
            }
        }
        for i in 0..n {
            start[i + 1] += start[i];
        }
        let mut fill = start.clone();
        let mut ops = vec![0u32; start[n] as usize];
        for (i, &k) in key.iter().enumerate() {
            if k != u32::MAX {
                ops[fill[k as usize] as usize] = i as u32;
                fill[k as usize] += 1;
            }
        }
        Self { start, ops, always }
    }

    /// The operators applicable in the packed state `words`, in increasing id order.
    pub(crate) fn applicable(&self, task: &Task, words: &[u64], out: &mut Vec<OpId>) {
        out.clear();
        let operators = task.operators();
        for &o in &self.always {
            if operators[o as usize].pre.holds_in(words) {
                out.push(OpId(o));
            }
        }
        for f in ones(words) {
            for &o in &self.ops[self.start[f] as usize..self.start[f + 1] as usize] {
                if operators[o as usize].pre.holds_in(words) {
                    out.push(OpId(o));
                }
            }
        }
        out.sort_unstable();
    }
}
