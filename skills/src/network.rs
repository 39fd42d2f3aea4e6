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

    #[inline]
    pub(crate) fn best(&self, config: usize) -> Option<u16> {
        let b = self.best[config];
        (b != UNSEEN).then_some(u16::from(b))
    }

    pub(crate) fn row(&self, config: usize) -> &[u32] {
        &self.counts[config * self.card..(config + 1) * self.card]
    }

    pub(crate) fn seen_configs(&self) -> usize {
        self.best.iter().filter(|&&b| b != UNSEEN).count()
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

    /// The value of `child` for a full parent assignment: the exact configuration's argmax, or
    /// the argmax of the counts pooled over relation bins within ±r, r = 1..=`radius`, taken at
    /// the first radius where the best count is at least (1 + `margin`) times the second (at the
    /// last radius the best is taken as it is).
    #[inline]
    pub(crate) fn lookup(
        &self,
        child: usize,
        assignment: &[u16],
        radius: u16,
        margin: f64,
    ) -> Lookup {
        let cpd = &self.cpds[child];
        if let Some(v) = cpd.best(cpd.config(assignment)) {
            return Lookup::Exact(v);
        }
        let mut pooled = [0u32; MAX_CARD];
        let mut scratch = [0u16; 16];
        let n = assignment.len().min(scratch.len());
        scratch[..n].copy_from_slice(&assignment[..n]);
        let cards =
            [self.bins.distance_count, self.bins.orientation_count, self.bins.inclination_count];
        for r in 1..=radius {
            pooled[..cpd.card].iter_mut().for_each(|c| *c = 0);
            let r = i32::from(r);
            for dd in -r..=r {
                let d = i32::from(assignment[RELATION]) + dd;
                if d < 0 || d >= cards[0] as i32 {
                    continue;
                }
                for dor in -r..=r {
                    let o = (i32::from(assignment[RELATION + 1]) + dor).rem_euclid(cards[1] as i32);
                    for dc in -r..=r {
                        let c = i32::from(assignment[RELATION + 2]) + dc;
                        if c < 0 || c >= cards[2] as i32 {
                            continue;
                        }
                        scratch[RELATION] = d as u16;
                        scratch[RELATION + 1] = o as u16;
                        scratch[RELATION + 2] = c as u16;
                        let row = cpd.row(cpd.config(&scratch[..n]));
                        for (p, &k) in pooled.iter_mut().zip(row) {
                            *p += k;
                        }
                    }
                }
            }
            let row = &pooled[..cpd.card];
            let Some((best, top)) = argmax(row) else { continue };
            let second = row.iter().enumerate().filter(|&(k, _)| k != best).map(|(_, &n)| n).max();
            let clear = f64::from(top) >= (1.0 + margin) * f64::from(second.unwrap_or(0));
            if clear && second != Some(top) || r == i32::from(radius) {
                return Lookup::Pooled(best as u16, r as u16);
            }
        }
        Lookup::Unseen
    }

    /// The relation bins of Δ in this network.
    #[inline]
    pub(crate) fn relation(&self, delta: &nalgebra::Vector3<f64>) -> Spherical {
        self.bins.relation(delta)
    }
}
