//! Executes plans with IS²L skills: perception (world -> facts), bindings (action -> skill), the
//! perception-action loop with replanning, MCAP recording and plots of runs.
//!
//! The data flow of `planner run` is the one in docs/architecture.md: load the domain folder
//! ([`Executor::load`]: domain and problem, `skills.yaml`, `perception.yaml`, `scene.yaml`, the
//! skills learned from `demos/`), observe and abstract the world, check it against `:init`, plan,
//! then run each step's bound skill in a closed loop until its effects are observed, replanning
//! from observed facts when a skill stalls or the world leaves what the plan needs
//! ([`Executor::run`]). The loop reaches the world only through the [`Robot`] trait: the
//! simulator is [`robot::SimulatedRobot`], any other robot goes to [`Executor::run_on`].
//!
//! ```
//! use executor::{Executor, RunConfig};
//!
//! // Doc tests run in the crate's folder; the kitchen is the paper's experiment 3.
//! let kitchen = std::path::Path::new("../domains/kitchen/heat_croissant.pddl");
//! let executor = Executor::load(kitchen, None)?;
//! let report = executor.run(&RunConfig { seed: 1, ..RunConfig::default() }, &mut ())?;
//! assert!(report.goal_reached, "{}", report.end_reason);
//! assert_eq!(report.initial_plan.len(), 7);
//! # Ok::<(), executor::Error>(())
//! ```

#![warn(missing_docs)]

pub mod binding;
mod body;
pub mod coverage;
pub mod cycle;
pub mod demo_reader;
pub mod domain_folder;
pub mod error;
mod executor;
pub mod exit;
pub mod experiment;
pub mod experiment_plot;
pub mod facts;
mod guard;
pub mod learn;
pub mod learning;
pub mod live;
pub mod monitor;
pub mod observer;
pub mod pending_file;
pub mod perception;
pub mod plot;
pub mod record;
mod repeller;
pub mod report;
pub mod robot;
pub mod run;
pub mod shard;
pub mod shard_results;
pub mod skill_plot;
pub mod skill_store;
pub mod snapshot;
pub mod step_eval;
mod text_file;

pub use domain_folder::DomainFolder;
pub use error::{Error, Result};
pub use executor::{DomainFiles, Executor};

pub use report::RunReport;
pub use robot::Robot;
pub use run::RunConfig;
