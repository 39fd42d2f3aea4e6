//! One Bayesian network of a skill (coarse or fine): discrete variables, the DAG, the CPDs learned
//! by counting, and inference by table lookup.
//!
//! Nodes: the parents `effect`, `distance`, `orientation`, `inclination` and one node per
//! high-level state; the children `move_dist`, `move_orien`, `move_inclin`, `next_openness`. With
//! all parents observed the children are independent given their parents, so the joint argmax is
//! the four separate argmaxes (paper eq. 5), and each is a lookup in a table precomputed at
//! learning time.
//!
//! CPDs: P(x | pa) = (n(x, pa) + α) / (n(pa) + α·|X|), a Dirichlet prior of α pseudo-counts per
//! cell (α = 1 is Laplace smoothing). The argmax does not depend on α; an unseen parent
//! configuration has the uniform distribution, which means "no movement known".

use petgraph::graph::DiGraph;
use serde::{Deserialize, Serialize};

use crate::discretisation::{Bins, Spherical};

/// Index of the first relation parent (`distance`, then `orientation`, `inclination`).
pub(crate) const RELATION: usize = 1;
/// Index of the first high-level state parent.
pub(crate) const FIRST_STATE: usize = 4;
/// The children, in this order.
pub const CHILD_NAMES: [&str; 4] = ["move_dist", "move_orien", "move_inclin", "next_openness"];
/// The most values a child may have (fixed-size buffers keep inference allocation-free).
pub(crate) const MAX_CARD: usize = 64;
const UNSEEN: u8 = u8::MAX;

/// A discrete variable and the names of its values.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Variable {
    /// The node name.
    pub name: String,
    /// The value names, in index order.
    pub values: Vec<String>,
}

impl Variable {
    pub(crate) fn card(&self) -> usize {
        self.values.len()
    }

    pub(crate) fn numbered(name: &str, prefix: &str, count: usize) -> Self {
        Self { name: name.to_owned(), values: (0..count).map(|k| format!("{prefix}{k}")).collect() }
    }
}

/// The discretised blocks (δ, H, Δx, ΔG) of one network, column by column.
#[derive(Debug, Clone, Default)]
pub(crate) struct Blocks {
    /// One column per parent variable.
    pub parents: Vec<Vec<u16>>,
    /// One column per child, in [`CHILD_NAMES`] order.
    pub children: [Vec<u16>; 4],
}

impl Blocks {
    pub(crate) fn with_parents(count: usize) -> Self {
        Self { parents: vec![Vec::new(); count], children: Default::default() }
    }

    pub(crate) fn len(&self) -> usize {
        self.children[0].len()
    }

    /// Moves every block of `other` to the end of these (same parent count).
    pub(crate) fn append(&mut self, other: &mut Blocks) {
        for (column, more) in self.parents.iter_mut().zip(&mut other.parents) {
            column.append(more);
        }
        for (column, more) in self.children.iter_mut().zip(&mut other.children) {
            column.append(more);
        }
    }

    pub(crate) fn push(&mut self, parents: &[u16], children: [u16; 4]) {
        for (column, &v) in self.parents.iter_mut().zip(parents) {
            column.push(v);
        }
        for (column, v) in self.children.iter_mut().zip(children) {
            column.push(v);
        }
    }
}

/// The CPD of one child: counts for every configuration of its parents, and the argmax table.
#[derive(Debug, Clone)]
pub(crate) struct Cpd {
    /// Indices of the parent variables, ascending.
    pub parents: Vec<usize>,
    /// Mixed-radix stride of each parent in the configuration index.
    strides: Vec<usize>,
    /// Cardinality of the child.
    pub card: usize,
    /// `counts[config * card + value]`.
    pub counts: Vec<u32>,
    /// The argmax of each configuration, or [`UNSEEN`].
    best: Vec<u8>,
    /// The answer for each configuration after the neighbour fallback: (value or [`UNSEEN`],
    /// radius pooled, 0 when exact). Filled by [`Network::prepare`].
    answer: Vec<(u8, u8)>,
    /// The paper's answer for each configuration: the argmax of the mean of the rows with data
    /// over the ±1 relation bins around it, or [`UNSEEN`] when none has data
    /// ([`crate::fallback::Fallback::Paper`]). Filled by [`Network::prepare`].
    paper: Vec<u8>,
}

impl Cpd {
    pub(crate) fn new(parents: Vec<usize>, cards: &[usize], card: usize) -> Self {
        let mut strides = vec![0; parents.len()];
        let mut configs = 1usize;
        for (k, &p) in parents.iter().enumerate().rev() {
            strides[k] = configs;
            configs *= cards[p];
        }
        Self {
            parents,
            strides,
            card,
            counts: vec![0; configs * card],
            best: vec![UNSEEN; configs],
            answer: vec![(UNSEEN, 0); configs],
            paper: vec![UNSEEN; configs],
        }
    }

    pub(crate) fn configs(&self) -> usize {
        self.best.len()
    }

    /// Configuration index of a full parent assignment.
    #[inline]
    pub(crate) fn config(&self, assignment: &[u16]) -> usize {
        self.parents.iter().zip(&self.strides).map(|(&p, &s)| usize::from(assignment[p]) * s).sum()
    }

    /// The parent values of a configuration index, in `parents` order.
    pub(crate) fn decode_config(&self, mut config: usize, cards: &[usize]) -> Vec<u16> {
        let mut values = vec![0; self.parents.len()];
        for (k, &p) in self.parents.iter().enumerate() {
            let stride = self.strides[k];
            values[k] = (config / stride) as u16;
            config %= stride;
            debug_assert!(usize::from(values[k]) < cards[p]);
        }
        values
    }

    pub(crate) fn count(&mut self, blocks: &Blocks, child: usize) {
        let mut assignment = vec![0u16; blocks.parents.len()];
        for row in 0..blocks.len() {
            for (a, column) in assignment.iter_mut().zip(&blocks.parents) {
                *a = column[row];
            }
            let config = self.config(&assignment);
            self.counts[config * self.card + usize::from(blocks.children[child][row])] += 1;
        }
        self.refresh();
    }

    /// Recomputes the argmax table from the counts.
    pub(crate) fn refresh(&mut self) {
        for config in 0..self.best.len() {
            let row = &self.counts[config * self.card..(config + 1) * self.card];
            self.best[config] = argmax(row).map_or(UNSEEN, |(k, _)| k as u8);
        }
    }

    pub(crate) fn row(&self, config: usize) -> &[u32] {
        &self.counts[config * self.card..(config + 1) * self.card]
    }

    pub(crate) fn seen_configs(&self) -> usize {
        self.best.iter().filter(|&&b| b != UNSEEN).count()
    }

    /// The paper's table: each configuration's row as probabilities (n + α) / (N + α·|X|) when
    /// it has data (rows without data are uniform, which moves no argmax, and are left out),
    /// summed over the ±1 relation bins, and its argmax.
    fn prepare_paper(&mut self, cards: &[usize], prior: f64) {
        let mut rows = vec![0.0f64; self.counts.len()];
        let mut with_data = vec![0u32; self.configs()];
        for config in 0..self.configs() {
            let row = self.row(config);
            let n: u32 = row.iter().sum();
            if n == 0 {
                continue;
            }
            with_data[config] = 1;
            let denominator = f64::from(n) + prior * self.card as f64;
            for (p, &c) in rows[config * self.card..(config + 1) * self.card].iter_mut().zip(row) {
                *p = (f64::from(c) + prior) / denominator;
            }
        }
        for (k, &p) in self.parents.iter().enumerate() {
            if (RELATION..RELATION + 3).contains(&p) {
                let wrap = p == RELATION + 1;
                rows = box_pass(&rows, self.card, self.strides[k], cards[p], 1, wrap);
                with_data = box_pass(&with_data, 1, self.strides[k], cards[p], 1, wrap);
            }
        }
        self.paper = (0..self.configs())
            .map(|config| {
                if with_data[config] == 0 {
                    return UNSEEN;
                }
                let row = &rows[config * self.card..(config + 1) * self.card];
                let mut best = 0;
                for (k, &p) in row.iter().enumerate() {
                    if p > row[best] {
                        best = k;
                    }
                }
                best as u8
            })
            .collect();
    }
}

/// The first index of the largest positive count.
fn argmax(row: &[u32]) -> Option<(usize, u32)> {
    let mut best: Option<(usize, u32)> = None;
    for (k, &n) in row.iter().enumerate() {
        if n > 0 && best.is_none_or(|(_, m)| n > m) {
            best = Some((k, n));
        }
    }
    best
}

/// Which of a skill's two networks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum NetworkKind {
    /// Big moves far from the reference object (P=8, Q=0.40 m by default).
    Coarse,
    /// Small moves near the reference object (P=7, Q=0.20 m by default).
    Fine,
}

impl std::fmt::Display for NetworkKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            NetworkKind::Coarse => "coarse",
            NetworkKind::Fine => "fine",
        })
    }
}

/// How an inferred child value was found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Lookup {
    /// The parent configuration was seen.
    Exact(u16),
    /// Pooled over neighbouring relation bins within this radius.
    Pooled(u16, u16),
    /// Nothing seen within the largest radius.
    Unseen,
}

/// One network: variables, structure, CPDs.
#[derive(Debug, Clone)]
pub struct Network {
    pub(crate) kind: NetworkKind,
    pub(crate) bins: Bins,
    pub(crate) parents: Vec<Variable>,
    pub(crate) children: [Variable; 4],
    pub(crate) cpds: [Cpd; 4],
    /// Number of blocks counted.
    pub(crate) blocks: usize,
}

impl Network {
    /// The network's bins.
    pub fn bins(&self) -> &Bins {
        &self.bins
    }

    /// Which network this is.
    pub fn kind(&self) -> NetworkKind {
        self.kind
    }

    /// The parent variables: effect, distance, orientation, inclination, then the states.
    pub fn parent_variables(&self) -> &[Variable] {
        &self.parents
    }

    /// The child variables, in [`CHILD_NAMES`] order.
    pub fn child_variables(&self) -> &[Variable; 4] {
        &self.children
    }

    /// Number of blocks the CPDs were counted from.
    pub fn block_count(&self) -> usize {
        self.blocks
    }

    /// The parents of child `child` (index into [`CHILD_NAMES`]), by name.
    pub fn parents_of(&self, child: usize) -> Vec<&str> {
        self.cpds[child].parents.iter().map(|&p| self.parents[p].name.as_str()).collect()
    }

    /// For each child: (parent configurations with data, all parent configurations).
    pub fn coverage(&self) -> [(usize, usize); 4] {
        std::array::from_fn(|c| (self.cpds[c].seen_configs(), self.cpds[c].configs()))
    }

    /// The DAG as a petgraph graph (node weights are variable names).
    pub fn graph(&self) -> DiGraph<String, ()> {
        let mut graph = DiGraph::new();
        let parents: Vec<_> = self.parents.iter().map(|v| graph.add_node(v.name.clone())).collect();
        for (c, child) in self.children.iter().enumerate() {
            let node = graph.add_node(child.name.clone());
            for &p in &self.cpds[c].parents {
                graph.add_edge(parents[p], node, ());
            }
        }
        graph
    }

    /// Precomputes every configuration's answer (exact or pooled), so that inference is one
    /// table read per child even when it falls back. The pooled counts of every configuration at
    /// radius r are a box sum over the relation bins, computed with one separable pass per
    /// relation parent (orientation wraps around, distance and inclination stop at their ends).
    ///
    /// It fills the paper's table too ([`crate::fallback::Fallback::Paper`], with the prior α).
    pub(crate) fn prepare(&mut self, radius: u16, margin: f64, prior: f64) {
        let cards: Vec<usize> = self.parents.iter().map(Variable::card).collect();
        for cpd in &mut self.cpds {
            cpd.prepare_paper(&cards, prior);
            let mut answers: Vec<(u8, u8)> =
                cpd.best.iter().map(|&b| if b == UNSEEN { (UNSEEN, 0) } else { (b, 0) }).collect();
            let mut pending: Vec<usize> =
                (0..cpd.configs()).filter(|&c| cpd.best[c] == UNSEEN).collect();
            for r in 1..=radius {
                if pending.is_empty() {
                    break;
                }
                let mut pooled = cpd.counts.clone();
                for (k, &p) in cpd.parents.iter().enumerate() {
                    if (RELATION..RELATION + 3).contains(&p) {
                        let wrap = p == RELATION + 1;
                        pooled = box_pass(&pooled, cpd.card, cpd.strides[k], cards[p], r, wrap);
                    }
                }
                pending.retain(|&config| {
                    let row = &pooled[config * cpd.card..(config + 1) * cpd.card];
                    let Some((best, top)) = argmax(row) else { return true };
                    let second =
                        row.iter().enumerate().filter(|&(k, _)| k != best).map(|(_, &n)| n).max();
                    let clear = f64::from(top) >= (1.0 + margin) * f64::from(second.unwrap_or(0))
                        && second != Some(top);
                    if clear || r == radius {
                        answers[config] = (best as u8, r.min(254) as u8);
                        false
                    } else {
                        true
                    }
                });
            }
            cpd.answer = answers;
        }
    }

    /// The value of `child` for a full parent assignment, from the table [`Network::prepare`]
    /// filled.
    #[inline]
    pub(crate) fn lookup(&self, child: usize, assignment: &[u16]) -> Lookup {
        let cpd = &self.cpds[child];
        match cpd.answer[cpd.config(assignment)] {
            (UNSEEN, _) => Lookup::Unseen,
            (v, 0) => Lookup::Exact(u16::from(v)),
            (v, r) => Lookup::Pooled(u16::from(v), u16::from(r)),
        }
    }

    /// The paper's value of `child` for a full parent assignment: `Exact` when the
    /// configuration itself has data (the value is still the ±1 mean), `Pooled(v, 1)` when
    /// only its neighbours have.
    #[inline]
    pub(crate) fn lookup_paper(&self, child: usize, assignment: &[u16]) -> Lookup {
        let cpd = &self.cpds[child];
        let config = cpd.config(assignment);
        match (cpd.paper[config], cpd.best[config]) {
            (UNSEEN, _) => Lookup::Unseen,
            (v, UNSEEN) => Lookup::Pooled(u16::from(v), 1),
            (v, _) => Lookup::Exact(u16::from(v)),
        }
    }

    /// Whether the demonstrations visited this parent configuration: every child's CPD has data
    /// for it.
    #[inline]
    pub(crate) fn saw(&self, assignment: &[u16]) -> bool {
        self.cpds.iter().all(|cpd| cpd.best[cpd.config(assignment)] != UNSEEN)
    }

    /// The relation bins of Δ in this network.
    #[inline]
    pub(crate) fn relation(&self, delta: &nalgebra::Vector3<f64>) -> Spherical {
        self.bins.relation(delta)
    }
}

/// One pass of a box sum of half-width `radius` along one parent dimension (stride, card).
fn box_pass<T: Copy + Default + std::ops::AddAssign>(
    counts: &[T],
    card: usize,
    stride: usize,
    dimension: usize,
    radius: u16,
    wrap: bool,
) -> Vec<T> {
    let mut out = vec![T::default(); counts.len()];
    let configs = counts.len() / card;
    let mut r = i64::from(radius);
    if wrap {
        // A window as wide as the circle must not count a bin twice.
        r = r.min((dimension as i64 - 1) / 2);
    }
    for config in 0..configs {
        let value = ((config / stride) % dimension) as i64;
        let base = config - value as usize * stride;
        let target = &mut out[config * card..(config + 1) * card];
        for offset in -r..=r {
            let mut v = value + offset;
            if wrap {
                v = v.rem_euclid(dimension as i64);
            } else if v < 0 || v >= dimension as i64 {
                continue;
            }
            let source = base + v as usize * stride;
            for (t, &c) in target.iter_mut().zip(&counts[source * card..(source + 1) * card]) {
                *t += c;
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A CPD over (distance 5, orientation 4, inclination 3) bins with three rows of data.
    fn cpd() -> (Cpd, Vec<usize>) {
        let cards = vec![1, 5, 4, 3];
        let mut cpd = Cpd::new(vec![1, 2, 3], &cards, 3);
        for (d, o, i, row) in [(1, 0, 1, [0, 5, 0]), (0, 3, 1, [2, 0, 0]), (2, 1, 2, [0, 0, 4])] {
            let config = cpd.config(&[0, d, o, i]);
            cpd.counts[config * 3..config * 3 + 3].copy_from_slice(&row);
        }
        cpd.refresh();
        (cpd, cards)
    }

    #[test]
    fn the_papers_rule_is_the_argmax_of_the_mean_over_one_bin_on_each_side_and_nothing_wider() {
        let (mut cpd, cards) = cpd();
        cpd.prepare_paper(&cards, 1.0);
        let paper = |d: u16, o: u16, i: u16| cpd.paper[cpd.config(&[0, d, o, i])];
        // All three rows around (d1, o0, i1), the orientation wrapping to o3: the mean of
        // (1/8, 6/8, 1/8), (3/5, 1/5, 1/5) and (1/7, 1/7, 5/7) is largest for value 1.
        assert_eq!(paper(1, 0, 1), 1);
        // Beside only (d0, o3, i1): its value, though this configuration has no data itself.
        assert_eq!(paper(0, 2, 1), 0);
        // Two bins from every row: nothing, where the default rule (radius 2) would answer.
        assert_eq!(paper(4, 2, 0), UNSEEN);
        assert_eq!(paper(4, 1, 2), UNSEEN);
        assert_eq!(paper(3, 2, 1), 2);
        // The mean weighs each bin alike, not each block: twenty blocks in one neighbour do not
        // outvote two neighbours.
        let config = cpd.config(&[0, 1, 2, 0]);
        cpd.counts[config * 3..config * 3 + 3].copy_from_slice(&[0, 0, 20]);
        let (near, far) = (cpd.config(&[0, 1, 1, 0]), cpd.config(&[0, 0, 1, 0]));
        for c in [near, far] {
            cpd.counts[c * 3..c * 3 + 3].copy_from_slice(&[3, 0, 0]);
        }
        cpd.refresh();
        cpd.prepare_paper(&cards, 1.0);
        // Around (d0, o1, i0) four rows have data: the two [3, 0, 0] and (d1, o0, i1) give
        // value 0 a mean of 1.50/4 against 1.37/4 for value 2, which pooled counts (20 to 6)
        // would pick.
        assert_eq!(cpd.paper[cpd.config(&[0, 0, 1, 0])], 0);
    }
}
