//! The executor's one error type. Every variant names the file (or record) and what was expected,
//! so the CLI can print it once and exit with the input-error code.

use std::path::PathBuf;

/// Everything that can go wrong loading a domain folder, running a plan or recording it.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    #[error("cannot read {path}: {source}")]
    Read { path: PathBuf, source: std::io::Error },

    #[error("cannot write {path}: {source}")]
    Write { path: PathBuf, source: std::io::Error },

    #[error("{path}:{line}:{column}: {message}")]
    Yaml { path: PathBuf, line: usize, column: usize, message: String },

    /// A configuration file parses but says something impossible (an unknown parameter, a
    /// predicate with no rule, a negative time-out).
    #[error("{path}: {message}")]
    Config { path: PathBuf, message: String },

    /// An action schema of the domain has no entry in `skills.yaml`.
    #[error(
        "{path}: action `{action}` has no skill binding (add an entry `{action}:` under `actions:`)"
    )]
    MissingBinding { path: PathBuf, action: String },

    /// An action named on the command line that has no skill to learn.
    #[error(
        "{path}: cannot learn a skill for action `{action}`: {why} (actions learned from demos: {known})"
    )]
    UnknownAction { path: PathBuf, action: String, why: String, known: String },

    /// A learned skill's variables (high-level states, effects) do not match its binding.
    #[error("{path}: action `{action}` is bound to skill `{skill}`, but {message}")]
    BindingMismatch { path: PathBuf, action: String, skill: String, message: String },

    /// The scene lacks an object the problem names, or its observed facts contradict `:init`.
    #[error("the scene {scene} does not match the problem {problem}: {message}")]
    SceneMismatch { scene: PathBuf, problem: PathBuf, message: String },

    /// The domain or problem file is wrong (the planner's error carries file, line and column).
    #[error(transparent)]
    Planner(Box<planner::Error>),

    /// Planning from the observed facts failed outright (not "no plan": that ends a run).
    #[error("planning: {0}")]
    Planning(String),

    #[error("skill `{skill}`: {message}")]
    Skill { skill: String, message: String },

    /// The scene or perturbation file is wrong.
    #[error(transparent)]
    Sim(Box<sim::Error>),

    #[error("recording {path}: {message}")]
    Record { path: PathBuf, message: String },

    #[error("plot {path}: {message}")]
    Plot { path: PathBuf, message: String },

    #[error(
        "unknown experiment `{0}` (expected heat-croissant, maze1, maze2 or perturbation-tests)"
    )]
    UnknownExperiment(String),
}

impl Error {
    /// Maps a YAML error to its file, line and column.
    pub(crate) fn yaml(path: &std::path::Path, err: &serde_yaml::Error) -> Self {
        let (line, column) = err.location().map_or((0, 0), |l| (l.line(), l.column()));
        Self::Yaml { path: path.to_path_buf(), line, column, message: err.to_string() }
    }

    pub(crate) fn config(path: &std::path::Path, message: impl Into<String>) -> Self {
        Self::Config { path: path.to_path_buf(), message: message.into() }
    }
}

/// The executor's result type.
pub type Result<T, E = Error> = std::result::Result<T, E>;
