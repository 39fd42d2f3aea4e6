//! PDDL and YAML planning domains, grounded into a STRIPS task and searched for a plan.
//!
//! Front end (parsing, AST, YAML, semantic checks) and back end (grounding, heuristics, search,
//! validation) live in separate files; this file only declares modules and re-exports the public API.

#![warn(missing_docs)]

// Front end: AST, PDDL and YAML readers and writers, semantic checks, loading.
mod ast;
mod check;
mod error;
mod load;
mod parse;
mod write;
mod yaml;

pub use ast::{
    Action, Atom, Condition, CostExpr, DerivedRule, Document, Domain, Effect, FunctionDecl,
    FunctionTerm, InitFact, Metric, PredicateDecl, Problem, Requirement, Span, TOTAL_COST, Term,
    TypeDecl, TypeRef, TypedName,
};
pub use check::{check_domain, check_problem};
pub use error::{Error, Location, NameKind, Snippet, Source, locate};
pub use load::{
    Format, domain_candidates, folder_domain_candidates, load, load_document, load_domain,
    locate_domain, parse_document, read_source,
};
pub use parse::{MAX_NESTING, parse_pddl};
pub use write::{write_condition, write_document, write_domain, write_problem};
pub use yaml::{parse_yaml, to_yaml};

// Back end: grounding, heuristics, search, plans, validation.
mod ground;
mod ground_action;
mod heuristic;
mod landmarks;
mod limits;
mod plan;
mod search;
mod solve;
mod stale_twin;
mod stratify;
mod task;
mod validate;

pub use ground::{GroundStats, ground, ground_with_init};
pub use ground_action::GroundAction;
pub use heuristic::{HeuristicKind, evaluate as evaluate_heuristic, initial_landmark_count};
pub use landmarks::{Landmark, LandmarkFact, Landmarks, landmarks};
pub use limits::{DEFAULT_MEMORY_LIMIT_MB, Limits, StopFlag};
pub use plan::{Outcome, Plan, PlanStep, SearchResult, SearchStats};
pub use search::{CostType, SearchAlgorithm, SearchConfig, search, search_reporting};
pub use solve::{Solution, solve, solve_files, solve_files_reporting};
pub use stale_twin::{StaleTwin, stale_twin};
pub use task::{
    Axiom, ConditionalEffect, FactId, GroundAtom, Literals, OpId, Operator, State, StateMismatch,
    StepAtoms, Task,
};
pub use validate::{PlanFailure, PlanLine, Validation, parse_plan, read_ipc_plan, validate};
