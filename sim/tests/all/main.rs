//! The simulator's integration tests: rules, scenes, perturbations, the demonstrator, determinism and the invariants every command sequence keeps.
//!
//! One test binary for the whole folder, one module per topic: linking one binary instead of
//! one per file is most of what `cargo test` spends on these tests.

mod demonstrator;
mod determinism;
mod invariants;
mod maze_geometry;
mod perturbations;
mod rules;
mod scene_errors;
mod shipped_demos;
mod teaching;
