//! The landmarks LM-cut found in each evaluated state, so that expanding a state can hand them to
//! its successors (incremental LM-cut) without computing them again.
//!
//! A landmark is a set of ground operators with a cost; it is stored once, when a cut finds it,
//! and a state holds the ids of its landmarks. A successor inherits most of its parent's
//! landmarks, so the ids are shared and a state costs four bytes per landmark plus its new cuts.

/// The landmark pool and, per state id, its landmark ids.
#[derive(Debug, Default)]
pub(crate) struct CutStore {
    /// Members of landmark `l`: `members[start[l]..start[l + 1]]` (ground operator ids).
    members: Vec<u32>,
    start: Vec<u32>,
    cost: Vec<u64>,
    /// Landmark ids of the states, `ids[range.0..range.1]` for each state id's range.
    ids: Vec<u32>,
    /// Per state id: its range in `ids`; `ABSENT` when nothing was stored for it.
    ranges: Vec<(u32, u32)>,
}

const ABSENT: (u32, u32) = (u32::MAX, u32::MAX);

impl CutStore {
    /// Adds a landmark with ground operators `members` and cost `cost`; returns its id.
    pub(crate) fn push_landmark(&mut self, members: &[u32], cost: u64) -> u32 {
        if self.start.is_empty() {
            self.start.push(0);
        }
        self.members.extend_from_slice(members);
        self.start.push(self.members.len() as u32);
        self.cost.push(cost);
        (self.cost.len() - 1) as u32
    }

    /// The number of landmarks stored.
    pub(crate) fn num_landmarks(&self) -> usize {
        self.cost.len()
    }

    /// Drops the landmarks from id `n` on (no state may hold them).
    pub(crate) fn truncate_landmarks(&mut self, n: usize) {
        if n < self.cost.len() {
            self.cost.truncate(n);
            self.start.truncate(n + 1);
            self.members.truncate(self.start[n] as usize);
        }
    }

    /// The ground operators of landmark `l`.
    #[inline]
    pub(crate) fn members(&self, l: u32) -> &[u32] {
        let l = l as usize;
        &self.members[self.start[l] as usize..self.start[l + 1] as usize]
    }

    /// The cost landmark `l` was counted with.
    #[inline]
    pub(crate) fn cost(&self, l: u32) -> u64 {
        self.cost[l as usize]
    }

    /// Records `lms` as the landmarks of state `id` (replacing what it held).
    pub(crate) fn set_state(&mut self, id: u32, lms: &[u32]) {
        let id = id as usize;
        if self.ranges.len() <= id {
            self.ranges.resize(id + 1, ABSENT);
        }
        let from = self.ids.len() as u32;
        self.ids.extend_from_slice(lms);
        self.ranges[id] = (from, self.ids.len() as u32);
    }

    /// The landmarks stored for state `id`, if any.
    pub(crate) fn of_state(&self, id: u32) -> Option<&[u32]> {
        match self.ranges.get(id as usize) {
            Some(&r) if r != ABSENT => Some(&self.ids[r.0 as usize..r.1 as usize]),
            _ => None,
        }
    }

    /// Bytes held (the search counts them against its memory bound).
    pub(crate) fn bytes(&self) -> u64 {
        (self.members.capacity() * 4
            + self.start.capacity() * 4
            + self.cost.capacity() * 8
            + self.ids.capacity() * 4
            + self.ranges.capacity() * 8) as u64
    }
}

#[cfg(test)]
mod tests {
    use super::CutStore;

    #[test]
    fn states_share_landmark_ids_and_unknown_states_have_none() {
        let mut s = CutStore::default();
        let a = s.push_landmark(&[3, 5], 2);
        let b = s.push_landmark(&[7], 1);
        s.set_state(0, &[a, b]);
        s.set_state(2, &[b]);
        assert_eq!(s.of_state(0), Some(&[a, b][..]));
        assert_eq!(s.of_state(1), None);
        assert_eq!(s.of_state(2), Some(&[b][..]));
        assert_eq!(s.of_state(9), None);
        assert_eq!(s.members(a), &[3, 5]);
        assert_eq!((s.cost(a), s.cost(b)), (2, 1));
        s.set_state(1, &[]);
        assert_eq!(s.of_state(1), Some(&[][..]));
        let c = s.push_landmark(&[1, 2, 4], 3);
        assert_eq!(s.num_landmarks(), 3);
        s.truncate_landmarks(2);
        assert_eq!(s.num_landmarks(), 2);
        assert_eq!(s.push_landmark(&[9], 1), c, "the id is given again");
        assert_eq!(s.members(c), &[9]);
        assert_eq!(s.members(b), &[7]);
    }
}
