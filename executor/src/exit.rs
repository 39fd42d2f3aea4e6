//! The exit codes of every front end, the `planner` command's and the Python package's
//! exceptions' `code`, Fast Downward's where they overlap, and which failure gets which: the same
//! failure has the same code in every subcommand and in Python. Documented in docs/cli.md.

use std::process::ExitCode;

use crate::Error;

/// Every exit code. Keep the table in docs/cli.md in step with this enum.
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

/// The exit code of a planner error: an unsupported feature 34, any other bad input 31.
pub fn of_planner(error: &planner::Error) -> Exit {
    if error.is_unsupported() { Exit::Unsupported } else { Exit::Input }
}

/// The exit code of a skills error: a skill file of another format version 34, a configuration
/// that is not possible 36, a stop the signal handlers asked for 130 or 143, any other bad input
/// (demo, skill file) 31. A stop the caller asked for is [`Exit::Interrupted`]; a front end that
/// tells SIGINT from SIGTERM says which.
pub fn of_skills(error: &skills::Error) -> Exit {
    match error {
        skills::Error::SkillVersion { .. } | skills::Error::McapUnsupported { .. } => {
            Exit::Unsupported
        }
        // Only the signal handlers' flag requests a stop.
        skills::Error::Stopped => Exit::Interrupted,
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
pub fn of_outcome(outcome: &planner::plan::SearchOutcome) -> Exit {
    match outcome {
        planner::plan::SearchOutcome::Solved(_) => Exit::Success,
        planner::plan::SearchOutcome::Unsolvable => Exit::Unsolvable,
        planner::plan::SearchOutcome::Incomplete => Exit::Incomplete,
        planner::plan::SearchOutcome::OutOfTime => Exit::OutOfTime,
        planner::plan::SearchOutcome::OutOfMemory => Exit::OutOfMemory,
    }
}

/// The exit code of an executor error: a domain needing `:durative-actions` exits 34 from a run
/// as from planning, an unsolvable task 11, a skill file of another version 34.
pub fn of_executor(error: &Error) -> Exit {
    use crate::monitor::MonitorError;
    match error {
        Error::Planner(e) => of_planner(e),
        Error::Skill { source, .. } => match source {
            skills::Error::Stopped => Exit::Interrupted,
            // A skill file of another version, a demo in a compression this build lacks.
            skills::Error::SkillVersion { .. } | skills::Error::McapUnsupported { .. } => {
                Exit::Unsupported
            }
            // Inside a domain folder a skill's configuration comes from skills.yaml: a bad file.
            _ => Exit::Input,
        },
        Error::Monitor(MonitorError::Ground(e)) => of_planner(e),
        Error::Monitor(MonitorError::NoPlan(outcome)) => of_outcome(outcome),
        // A step the caller asked for that does not apply in the observed world.
        Error::Monitor(_) | Error::NoStart { .. } => Exit::Config,
        Error::UnknownAction { .. } | Error::UnknownExperiment(_) | Error::Shard(_) => Exit::Config,
        // Shards' files that do not merge are bad inputs, as any other file.
        Error::Merge(_) => Exit::Input,
        // `--live ADDR` names an address this machine cannot listen on (or one in use).
        Error::Live { .. } => Exit::Config,
        Error::Robot(_) => Exit::Robot,
        Error::WorldMismatch { .. } => Exit::WorldMismatch,
        _ => Exit::Input,
    }
}
