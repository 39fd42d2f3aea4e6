//! PDDL and YAML planning domains, grounded into a STRIPS task and searched for a plan.
//!
//! Front end (parsing, AST, YAML, semantic checks) and back end (grounding, heuristics, search,
//! validation) live in separate files; this file only declares modules and re-exports the public API.

#![warn(missing_docs)]

// Front end: AST, PDDL and YAML readers and writers, semantic checks, loading.
pub mod ast;
pub mod check;
pub mod error;
pub mod load;
pub mod parse;
pub mod write;
pub mod yaml;

pub use ast::{Document, Domain, Problem};

pub use error::{Error, Location};
pub use load::load;

// Back end: grounding, heuristics, search, plans, validation.
pub mod ground;
pub mod ground_action;
pub mod heuristic;
pub mod landmarks;
pub mod limits;
pub mod plan;
pub mod search;
pub mod solve;
pub mod stale_twin;
mod stratify;
pub mod task;
pub mod validate;

pub use plan::Plan;

pub use solve::solve;

pub use task::Task;
pub use validate::validate;
