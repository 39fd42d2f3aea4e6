//! End-to-end tests of the `planner` command: every subcommand through the CLI, runs of the paper's experiments, and the exit codes.
//!
//! One test binary for the whole folder, one module per topic: linking one binary instead of
//! one per file is most of what `cargo test` spends on these tests.

#[path = "../support/environment.rs"]
mod environment;
/// The independent CycloneDDS arm's scene.
#[cfg(feature = "ros2")]
#[path = "../../ros2/tests/fake_robot_scene.rs"]
mod fake_robot_scene;
/// The fuzz targets' entry points, replayed on stable by `fuzz_regressions`.
#[path = "../../fuzz/src/readers.rs"]
#[allow(dead_code)] // `seed_corpus` is the fuzz targets' alone
mod fuzz_readers;

mod cli_convert;
mod cli_demo;
mod cli_general;
mod cli_plan;
mod cli_reference;
mod cli_sim_model;
mod cli_skill_plot;
mod cli_skills;
mod cli_validate;
mod deadlines;
mod domain_folder;
mod exit_codes;
mod experiment_shards;
mod experiments;
mod fuzz_inputs;
mod fuzz_regressions;
mod learning_path;
mod live_view;
mod lz4_mcap;
mod output_safety;
mod progress;
mod ros2_bag;
#[cfg(feature = "ros2")]
mod ros2_peer;
#[cfg(feature = "ros2")]
mod ros2_robot;
mod run_errors;
mod run_kitchen;
mod run_maze;
mod run_mujoco;
mod run_perturbations;
mod schemas;
mod signals;
mod skill_eval_step;
mod tutorial;
#[cfg(feature = "ros2")]
mod world_mismatch;
mod yaml_nesting;
