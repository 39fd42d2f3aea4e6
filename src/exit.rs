//! Exit codes of the `planner` command, Fast Downward's where they overlap. Documented in README.md.

use std::process::ExitCode;

/// Every exit code `planner` returns. Keep the table in README.md in step with this enum.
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

    /// Flags that do not make sense.
    pub fn config(message: impl std::fmt::Display) -> Self {
        Self::new(Exit::Config, miette::miette!("{message}"))
    }
}

/// What every command returns.
pub type CommandResult = Result<Exit, Failure>;
