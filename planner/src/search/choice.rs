//! What a user asks of the search, as a command line's flags or a Python call's keywords say it
//! (`optimal`, `search`, `heuristic`, `anytime`, ...), checked and turned into a
//! [`SearchConfig`]: the defaults each choice implies and the combinations that make no sense,
//! said once for every front end.
//!
//! ```
//! use planner::search::{SearchAlgorithm, choice::SearchChoice};
//! use planner::heuristic::HeuristicKind;
//!
//! let config = SearchChoice { optimal: true, ..SearchChoice::default() }.config()?;
//! assert_eq!((config.algorithm, config.heuristic), (SearchAlgorithm::Astar, HeuristicKind::LmCut));
//! let wrong = SearchChoice { optimal: true, heuristic: Some(HeuristicKind::Ff), ..SearchChoice::default() };
//! assert!(wrong.config().is_err());
//! # Ok::<(), planner::search::choice::ChoiceError>(())
//! ```

use crate::heuristic::HeuristicKind;
use crate::search::{CostType, SearchAlgorithm, SearchConfig};

/// The search as asked for; `None` leaves the choice to the defaults.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SearchChoice {
    /// A cost-optimal plan: A* with an admissible heuristic (LM-cut unless another is named).
    pub optimal: bool,
    /// The algorithm: LAMA by default, greedy best-first when a heuristic is named, A* when
    /// optimal.
    pub algorithm: Option<SearchAlgorithm>,
    /// The heuristic: h_FF for greedy searches, LM-cut for A*.
    pub heuristic: Option<HeuristicKind>,
    /// Keep improving the first plan (satisficing searches only).
    pub anytime: bool,
    /// What the greedy searches count per action.
    pub cost_type: CostType,
    /// Type-based exploration in LAMA's alternation.
    pub type_based: bool,
    /// A*'s deferred evaluation.
    pub deferred_evaluation: bool,
    /// Only plans cheaper than this.
    pub bound: Option<u64>,
}

impl Default for SearchChoice {
    /// The default planner: LAMA's first search, then plan improvement.
    fn default() -> Self {
        Self {
            optimal: false,
            algorithm: None,
            heuristic: None,
            anytime: false,
            cost_type: CostType::One,
            type_based: true,
            deferred_evaluation: true,
            bound: None,
        }
    }
}

/// A combination of choices that makes no sense, said in words that name the choices.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct ChoiceError(pub String);

impl SearchChoice {
    /// The search configuration these choices give, or why they do not go together.
    pub fn config(&self) -> Result<SearchConfig, ChoiceError> {
        let fail = |message: &str| Err(ChoiceError(message.to_owned()));
        let algorithm = match (self.optimal, self.algorithm) {
            (true, None | Some(SearchAlgorithm::Astar)) => SearchAlgorithm::Astar,
            (true, Some(other)) => {
                return Err(ChoiceError(format!(
                    "optimal planning needs A*, but search {other} was asked for; drop one of them"
                )));
            }
            (false, None) if self.heuristic.is_some() => SearchAlgorithm::Gbfs,
            (false, None) => SearchAlgorithm::Lama,
            (false, Some(algorithm)) => algorithm,
        };
        let heuristic = match self.heuristic {
            None => match algorithm {
                SearchAlgorithm::Astar => HeuristicKind::LmCut,
                SearchAlgorithm::Bfs => HeuristicKind::Blind,
                SearchAlgorithm::Lama | SearchAlgorithm::Gbfs | SearchAlgorithm::EagerGbfs => {
                    HeuristicKind::Ff
                }
            },
            Some(_) if algorithm == SearchAlgorithm::Lama => {
                return fail(
                    "search lama uses h_FF and landmarks; name no heuristic or choose search gbfs",
                );
            }
            Some(_) if algorithm == SearchAlgorithm::Bfs => {
                return fail(
                    "breadth-first search uses no heuristic; name none or choose another search",
                );
            }
            Some(h) => h,
        };
        if self.optimal && !heuristic.is_admissible() {
            return Err(ChoiceError(format!(
                "optimal planning needs an admissible heuristic (lmcut, hmax or blind), not {heuristic}"
            )));
        }
        if self.anytime && !matches!(algorithm, SearchAlgorithm::Lama | SearchAlgorithm::Gbfs) {
            return fail(
                "anytime improves the plan of a satisficing search (lama or gbfs); drop optimal or the search",
            );
        }
        Ok(SearchConfig {
            algorithm,
            heuristic,
            preferred_operators: heuristic == HeuristicKind::Ff,
            bound: self.bound,
            anytime: self.anytime,
            cost_type: self.cost_type,
            type_based: self.type_based,
            deferred_evaluation: self.deferred_evaluation,
        })
    }
}
