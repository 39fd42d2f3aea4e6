//! The skills crate's integration tests: demonstrations, the diffeomorphism, discretisation, learning, structure, evaluation and refused inputs.
//!
//! One test binary for the whole folder, one module per topic: linking one binary instead of
//! one per file is most of what `cargo test` spends on these tests.

mod common;
mod demonstration;
mod diffeomorphism;
mod discretisation;
mod evaluation;
mod refused_inputs;
mod skill;
mod structure;
