//! Exit codes of the `planner` command, Fast Downward's where they overlap. Documented in docs/cli.md.

pub use executor::exit::Exit;
use executor::exit::{of_executor, of_planner, of_skills};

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

impl From<planner::Error> for Failure {
    fn from(error: planner::Error) -> Self {
        Self::new(of_planner(&error), error)
    }
}

impl From<skills::Error> for Failure {
    fn from(error: skills::Error) -> Self {
        if matches!(error, skills::Error::Stopped) {
            return crate::signals::stopped_failure("nothing was written");
        }
        Self::new(of_skills(&error), miette::Report::from_err(error))
    }
}

impl From<sim::Error> for Failure {
    fn from(error: sim::Error) -> Self {
        Self::input(miette::Report::from_err(error))
    }
}

impl From<executor::Error> for Failure {
    /// Each executor error gets the code the same failure has in every other subcommand
    /// ([`executor::exit::of_executor`]), its diagnostic printed with its causes.
    fn from(error: executor::Error) -> Self {
        // The planner's own diagnostic, with its source snippet.
        if let executor::Error::Planner(e) = error {
            return Self::from(*e);
        }
        // Learning or an evaluation stopped by a signal, before anything was written.
        if let executor::Error::Skill { source: skills::Error::Stopped, .. } = error {
            return crate::signals::stopped_failure("nothing was written");
        }
        Self::new(of_executor(&error), miette::Report::from_err(error))
    }
}
