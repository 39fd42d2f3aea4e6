//! The state registry: every state the search has seen, bit-packed in one arena, deduplicated by
//! an open-addressing hash table of state ids.

/// Marks an empty hash slot.
const EMPTY: u32 = u32::MAX;

/// Packed states with dense ids.
#[derive(Debug)]
pub(crate) struct Registry {
    words: usize,
    data: Vec<u64>,
    table: Vec<u32>,
    len: usize,
}

#[inline]
fn hash(state: &[u64]) -> u64 {
    // A multiply-rotate hash over the words (FxHash's mixing, then a final avalanche).
    let mut h: u64 = 0x9e37_79b9_7f4a_7c15;
    for &w in state {
        h = (h.rotate_left(5) ^ w).wrapping_mul(0x517c_c1b7_2722_0a95);
    }
    h ^= h >> 29;
    h = h.wrapping_mul(0xbf58_476d_1ce4_e5b9);
    h ^ (h >> 32)
}

impl Registry {
    pub(crate) fn new(words: usize) -> Self {
        Self { words, data: Vec::new(), table: vec![EMPTY; 1024], len: 0 }
    }

    /// Number of states.
    pub(crate) fn len(&self) -> usize {
        self.len
    }

    /// The packed state with this id.
    #[inline]
    pub(crate) fn get(&self, id: u32) -> &[u64] {
        let start = id as usize * self.words;
        &self.data[start..start + self.words]
    }

    /// The id of `state`, and whether it was new (then it is stored).
    #[inline]
    pub(crate) fn insert(&mut self, state: &[u64]) -> (u32, bool) {
        debug_assert_eq!(state.len(), self.words);
        if (self.len + 1) * 4 > self.table.len() * 3 {
            self.grow();
        }
        let mask = self.table.len() - 1;
        let mut slot = hash(state) as usize & mask;
        loop {
            let id = self.table[slot];
            if id == EMPTY {
                let new_id = self.len as u32;
                self.table[slot] = new_id;
                self.data.extend_from_slice(state);
                self.len += 1;
                return (new_id, true);
            }
            if self.get(id) == state {
                return (id, false);
            }
            slot = (slot + 1) & mask;
        }
    }

    /// Whether `state` is stored.
    #[inline]
    pub(crate) fn contains(&self, state: &[u64]) -> bool {
        let mask = self.table.len() - 1;
        let mut slot = hash(state) as usize & mask;
        loop {
            let id = self.table[slot];
            if id == EMPTY {
                return false;
            }
            if self.get(id) == state {
                return true;
            }
            slot = (slot + 1) & mask;
        }
    }

    fn grow(&mut self) {
        let new_len = self.table.len() * 2;
        let mut table = vec![EMPTY; new_len];
        let mask = new_len - 1;
        for id in 0..self.len as u32 {
            let mut slot = hash(self.get(id)) as usize & mask;
            while table[slot] != EMPTY {
                slot = (slot + 1) & mask;
            }
            table[slot] = id;
        }
        self.table = table;
    }

    /// Bytes held (capacity, as the allocator sees it).
    pub(crate) fn bytes(&self) -> u64 {
        (self.data.capacity() * 8 + self.table.capacity() * 4) as u64
    }
}
