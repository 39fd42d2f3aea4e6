//! The planner's integration tests: the grammar (one topic per file), error snapshots, grounding, search, plan improvement, limits and round trips.
//!
//! One test binary for the whole folder, one module per topic: linking one binary instead of
//! one per file is most of what `cargo test` spends on these tests.

mod classic_domains;
mod common;
mod deferred_evaluation;
mod derived_adl;
mod errors;
mod errors_limits;
mod grammar_action_costs;
mod grammar_adl;
mod grammar_ipc_quirks;
mod grammar_requirements;
mod grammar_typing;
mod grammar_yaml;
mod ground_adl;
mod ground_order;
mod grounding_limits;
mod kitchen_plan;
mod landmarks;
mod plan_improvement;
mod proptest_search;
mod roundtrip_domains;
mod roundtrip_property;
mod search_limits;
mod type_based;
mod unreachable_goal;
