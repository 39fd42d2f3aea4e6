//! Score-based structure learning (the paper's Fig. 5): which high-level state nodes are parents
//! of which movement node.
//!
//! `effect` is always a parent of every child (one skill may hold several effects). The candidate
//! arcs are those from each state node — the relation state's `distance`, `orientation`,
//! `inclination` and each high-level state — into each child. Because every candidate arc goes
//! from a root into a leaf no cycle can arise, and the score decomposes over children, so each
//! child's parent set is found by its own greedy hill climbing from `effect` alone: repeatedly
//! apply the single arc addition or removal that raises the score most, until none does.
//!
//! Score of a child X with parent set Pa over N blocks: the log-likelihood
//! Σ n(x, pa) ln(n(x, pa) / n(pa)) minus a penalty per free parameter, (|X| − 1) per parent
//! configuration *with data* (unseen configurations keep the prior, nothing is estimated for
//! them): ½ ln N for BIC, 1 for AIC.

use serde::{Deserialize, Serialize};

use crate::network::Blocks;

/// The penalised score of structure learning.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Score {
    /// Bayesian information criterion: ½ ln N per free parameter.
    #[default]
    Bic,
    /// Akaike information criterion: 1 per free parameter.
    Aic,
}

/// How the DAG of a skill's networks is chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Structure {
    /// Every parent (effect, relation, every state) into every child (the paper's default).
    #[default]
    Fixed,
    /// Arcs from state nodes into children chosen by hill climbing on [`Score`].
    Learned,
}

/// The parent sets of the four children, each ascending.
pub(crate) fn parent_sets(
    blocks: &Blocks,
    cards: &[usize],
    child_cards: [usize; 4],
    structure: Structure,
    score: Score,
) -> [Vec<usize>; 4] {
    let all: Vec<usize> = (0..cards.len()).collect();
    let base = [0usize];
    std::array::from_fn(|child| match structure {
        Structure::Fixed => all.clone(),
        Structure::Learned => climb(blocks, cards, child, child_cards[child], &base, score),
    })
}

fn climb(
    blocks: &Blocks,
    cards: &[usize],
    child: usize,
    child_card: usize,
    base: &[usize],
    score: Score,
) -> Vec<usize> {
    let mut current: Vec<usize> = base.to_vec();
    let mut current_score = family_score(blocks, cards, child, child_card, &current, score);
    loop {
        let mut best: Option<(f64, Vec<usize>)> = None;
        for candidate in 1..cards.len() {
            let mut next = current.clone();
            if let Some(at) = next.iter().position(|&p| p == candidate) {
                next.remove(at);
            } else {
                next.push(candidate);
                next.sort_unstable();
            }
            let s = family_score(blocks, cards, child, child_card, &next, score);
            if s > current_score + 1e-9 && best.as_ref().is_none_or(|(b, _)| s > *b) {
                best = Some((s, next));
            }
        }
        match best {
            Some((s, next)) => {
                current = next;
                current_score = s;
            }
            None => return current,
        }
    }
}

/// The penalised log-likelihood of `child` given `parents`.
pub(crate) fn family_score(
    blocks: &Blocks,
    cards: &[usize],
    child: usize,
    child_card: usize,
    parents: &[usize],
    score: Score,
) -> f64 {
    let n = blocks.len();
    if n == 0 {
        return 0.0;
    }
    // Key = parent configuration * card + child value; sorting groups the counts.
    let mut keys: Vec<u64> = (0..n)
        .map(|row| {
            let mut config = 0u64;
            for &p in parents {
                config = config * cards[p] as u64 + u64::from(blocks.parents[p][row]);
            }
            config * child_card as u64 + u64::from(blocks.children[child][row])
        })
        .collect();
    keys.sort_unstable();
    let mut log_likelihood = 0.0;
    let mut configs = 0usize;
    let mut i = 0;
    while i < n {
        let config = keys[i] / child_card as u64;
        let mut j = i;
        let mut cells: Vec<f64> = Vec::new();
        while j < n && keys[j] / child_card as u64 == config {
            let mut k = j;
            while k < n && keys[k] == keys[j] {
                k += 1;
            }
            cells.push((k - j) as f64);
            j = k;
        }
        let total = (j - i) as f64;
        log_likelihood += cells.iter().map(|&c| c * (c / total).ln()).sum::<f64>();
        configs += 1;
        i = j;
    }
    let per_parameter = match score {
        Score::Bic => 0.5 * (n as f64).ln(),
        Score::Aic => 1.0,
    };
    log_likelihood - per_parameter * ((child_card - 1) * configs) as f64
}
