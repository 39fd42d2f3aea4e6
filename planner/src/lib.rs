//! PDDL and YAML planning domains, grounded into a STRIPS task and searched for a plan.
//!
//! Front end (parsing, AST, YAML, semantic checks) and back end (grounding, heuristics, search,
//! validation) live in separate files; this file only declares modules and re-exports the public API.

mod ast;

pub use ast::{
    Action, Atom, Condition, CostExpr, Document, Domain, Effect, FunctionDecl, FunctionTerm,
    InitFact, Metric, PredicateDecl, Problem, Requirement, Span, TOTAL_COST, Term, TypeDecl,
    TypeRef, TypedName,
};
