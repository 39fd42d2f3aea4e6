//! Executes plans with IS²L skills: perception (world -> facts), bindings (action -> skill), the
//! perception-action loop with replanning, MCAP recording and plots of runs.
//!
//! The data flow of `planner run` is the one in docs/architecture.md: load the domain folder
//! ([`Executor::load`]: domain and problem, `skills.yaml`, `perception.yaml`, `scene.yaml`, the
//! skills learned from `demos/`), observe and abstract the world, check it against `:init`, plan,
//! then run each step's bound skill in a closed loop until its effects are observed, replanning
//! from observed facts when a skill stalls or the world leaves what the plan needs
//! ([`Executor::run`]). The loop reaches the world only through the [`Robot`] trait: the
//! simulator is [`SimulatedRobot`], any other robot goes to [`Executor::run_on`].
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

mod binding;
mod body;
mod coverage;
mod cycle;
mod demo_reader;
mod domain_folder;
mod error;
mod executor;
mod experiment;
mod experiment_plot;
mod facts;
mod guard;
mod learn;
mod learning;
mod live;
mod monitor;
mod observer;
mod pending_file;
mod perception;
mod plot;
mod record;
mod repeller;
mod report;
mod robot;
mod run;
mod skill_plot;
mod skill_store;
mod snapshot;
mod step_eval;
mod text_file;

pub use binding::{
    Binding, BindingKind, BindingSet, Signature, StartPose, StateSource, skills_schema,
};
pub use coverage::SkillCoverage;
pub use cycle::{ActionCycle, CycleError};
pub use demo_reader::{BagReader, DemoFormat, DemoReader};
pub use domain_folder::{DomainFolder, MissingFile};
pub use error::{Error, RecordError, Result};
pub use executor::{DomainFiles, Executor};
pub use experiment::{
    Experiment, ExperimentProblem, FirstTries, Summary, maze_final_error, run_seeds,
    run_seeds_until, run_seeds_watched, wilson_interval,
};
pub use experiment_plot::{ExperimentBar, experiment_bars, plot_experiment};
pub use facts::{Fact, FactDiff, FactSet, format_facts};
pub use learn::{SkillJob, domain_skill_jobs};
pub use learning::{FinePositions, FineWithin, LearningOverrides, OverrideError};
pub use live::{DEFAULT_ADDR as LIVE_DEFAULT_ADDR, LivePublisher, LiveServer, LiveStats};
pub use monitor::{MonitorError, Step};
pub use observer::{MovementRecord, Observers, RunObserver, RunStart};
pub use pending_file::PendingFile;
pub use perception::{
    DEFAULT_SETTLE_CYCLES, MAX_SETTLE_CYCLES, Perceive, Perception, PerceptionBuilder,
    PerceptionConfig, RuleConfig, Side, Universe,
};
pub use plot::RunTrace;
pub use record::{ChannelDef, ChannelSink, RunChannels, RunRecorder, run_channels};
pub use report::{ActionReport, KnockReport, Outcome, PerturbationReport, Replan, RunReport};
pub use robot::{ArmState, Robot, RobotError, SimulatedRobot, object_view};
pub use run::{Execution, PerturbationSource, RunConfig};
pub use skill_plot::{Plane, SkillPlotConfig, SkillPlotSummary, plot_skill};
pub use skill_store::DataChoices;
pub use snapshot::{AttrValue, ObjectView, ShapeKind, Snapshot};
pub use step_eval::{MAX_STEP_EVAL_STARTS, StepEvalConfig, StepEvalReport};
