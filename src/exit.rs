//! Exit codes of the `planner` command, Fast Downward's where they overlap. Documented in docs/cli.md.

use std::process::ExitCode;

/// Every exit code `planner` returns. Keep the table in docs/cli.md in step with this enum.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Exit {
    /// A plan was found, a plan is valid, a run reached its goal, a file was written.
    Success = 0,
    /// The command ran and its answer is negative: the plan does not validate, the run ended
    /// without reaching the goal, an experiment missed its success criterion.
    Negative = 1,
    /// The command line itself is malformed (clap's own code).
    Usage = 2,
    /// The search proved the task unsolvable.
    Unsolvable = 11,
    /// The search ended without a plan and without a proof (an incomplete search gave up).
    Incomplete = 12,
    /// The search hit the memory bound.
    OutOfMemory = 22,
    /// The search hit `--timeout`.
    OutOfTime = 23,
    /// An input file is wrong: PDDL, YAML, demonstration, skill, scene, plan or perturbation file.
    Input = 31,
    /// The input uses a feature planner does not support (a PDDL requirement, a file version).
    Unsupported = 34,
    /// A bug in planner (a caught panic, a broken invariant).
    Internal = 35,
    /// Flags that parse but do not make sense together or name something that does not exist.
    Config = 36,
    /// The robot failed during a run (an observation lost, stale or impossible, its transport
    /// down); the arm was told to stop first.
    Robot = 40,
    /// The world a run observes contradicts the problem's `:init` after settling over several
    /// control cycles (sensor noise settles; this does not): neither a bad file (the same files
    /// can match another world) nor a robot fault. `planner run` ends before the first action.
    /// In the simulator the scene is checked against the problem when loading, and a scene that
    /// contradicts it is a bad file (31).
    WorldMismatch = 41,
    /// SIGINT stopped the command (a run ends its recording first; nothing partial is left), as
    /// shells report a process ended by SIGINT (128 + 2).
    Interrupted = 130,
    /// SIGTERM stopped the command, as SIGINT does (128 + 15); SIGTERM wins when both came.
    Terminated = 143,
}

impl From<Exit> for ExitCode {
    fn from(code: Exit) -> Self {
        ExitCode::from(code as u8)
    }
}

/// A command that failed: what to print and which code to exit with. Each error is reported once,
/// by `main`.
#[derive(Debug)]
pub struct Failure {
    pub code: Exit,
    /// What to print on stderr; `None` ends the command without a word (a closed stdout pipe).
    pub report: Option<miette::Report>,
}

impl Failure {
    pub fn new(code: Exit, report: impl Into<miette::Report>) -> Self {
        Self { code, report: Some(report.into()) }
    }

    /// Ends the command with `code` and prints nothing.
    pub fn quiet(code: Exit) -> Self {
        Self { code, report: None }
    }

    /// A bad input file.
    pub fn input(report: impl Into<miette::Report>) -> Self {
        Self::new(Exit::Input, report)
    }

    /// Flags that do not make sense, said in words.
    pub fn config(message: impl std::fmt::Display) -> Self {
        Self::new(Exit::Config, miette::miette!("{message}"))
    }

    /// Flags that do not make sense, as a library error found it: printed with its causes,
    /// `context` first (the flag it came from).
    pub fn config_error(
        context: impl std::fmt::Display + Send + Sync + 'static,
        error: impl std::error::Error + Send + Sync + 'static,
    ) -> Self {
        Self::new(Exit::Config, miette::Report::from_err(error).wrap_err(context))
    }
}

/// What every command returns.
pub type CommandResult = Result<Exit, Failure>;

/// The exit code of a planner error: an unsupported feature 34, any other bad input 31.
fn planner_code(error: &planner::Error) -> Exit {
    if error.is_unsupported() { Exit::Unsupported } else { Exit::Input }
}

/// The exit code of a skills error: a skill file of another format version 34, a configuration
/// that is not possible 36, a stop the signal handlers asked for 130 or 143, any other bad input
/// (demo, skill file) 31.
fn skills_code(error: &skills::Error) -> Exit {
    match error {
        skills::Error::SkillVersion { .. } | skills::Error::McapUnsupported { .. } => {
            Exit::Unsupported
        }
        // Only the signal handlers' flag requests a stop.
        skills::Error::Stopped => crate::signals::exit_code(),
        skills::Error::Config { .. }
        | skills::Error::OutOfRange { .. }
        | skills::Error::NoReferenceObject
        | skills::Error::NoDemonstrations
        | skills::Error::UnknownEffect { .. }
        | skills::Error::AmbiguousReference { .. } => Exit::Config,
        _ => Exit::Input,
    }
}

/// The exit code of a plan search that ended without a plan, as `planner plan` exits.
fn outcome_code(outcome: &planner::plan::SearchOutcome) -> Exit {
    match outcome {
        planner::plan::SearchOutcome::Solved(_) => Exit::Success,
        planner::plan::SearchOutcome::Unsolvable => Exit::Unsolvable,
        planner::plan::SearchOutcome::Incomplete => Exit::Incomplete,
        planner::plan::SearchOutcome::OutOfTime => Exit::OutOfTime,
        planner::plan::SearchOutcome::OutOfMemory => Exit::OutOfMemory,
    }
}

impl From<planner::Error> for Failure {
    fn from(error: planner::Error) -> Self {
        Self::new(planner_code(&error), error)
    }
}

impl From<skills::Error> for Failure {
    fn from(error: skills::Error) -> Self {
        if matches!(error, skills::Error::Stopped) {
            return crate::signals::stopped_failure("nothing was written");
        }
        Self::new(skills_code(&error), miette::Report::from_err(error))
    }
}

impl From<sim::Error> for Failure {
    fn from(error: sim::Error) -> Self {
        Self::input(miette::Report::from_err(error))
    }
}

impl From<executor::Error> for Failure {
    /// Each executor error gets the code the same failure has in every other subcommand: a
    /// domain needing `:durative-actions` exits 34 from `planner run` as from `planner plan`,
    /// an unsolvable task 11, a skill file of another version 34.
    fn from(error: executor::Error) -> Self {
        use executor::{Error, monitor::MonitorError};
        // The planner's own diagnostic, with its source snippet.
        if let Error::Planner(e) = error {
            return Self::from(*e);
        }
        // Learning or an evaluation stopped by a signal, before anything was written.
        if let Error::Skill { source: skills::Error::Stopped, .. } = error {
            return crate::signals::stopped_failure("nothing was written");
        }
        let code = match &error {
            Error::Monitor(MonitorError::Ground(e)) => planner_code(e),
            Error::Monitor(MonitorError::NoPlan(outcome)) => outcome_code(outcome),
            // A step the caller asked for that does not apply in the observed world.
            Error::Monitor(_) | Error::NoStart { .. } => Exit::Config,
            // Inside a domain folder a skill's configuration comes from skills.yaml: a bad file.
            // A skill file of another version, a demo in a compression this build lacks.
            Error::Skill {
                source: skills::Error::SkillVersion { .. } | skills::Error::McapUnsupported { .. },
                ..
            } => Exit::Unsupported,
            Error::UnknownAction { .. } | Error::UnknownExperiment(_) | Error::Shard(_) => {
                Exit::Config
            }
            // Shards' files that do not merge are bad inputs, as any other file.
            Error::Merge(_) => Exit::Input,
            // `--live ADDR` names an address this machine cannot listen on (or one in use).
            Error::Live { .. } => Exit::Config,
            Error::Robot(_) => Exit::Robot,
            Error::WorldMismatch { .. } => Exit::WorldMismatch,
            _ => Exit::Input,
        };
        Self::new(code, miette::Report::from_err(error))
    }
}
