//! The executor's error types. Every variant names the file (or record) and what was expected,
//! and keeps the error it comes from as its `source`, so the CLI prints the chain once and maps
//! each kind to its exit code in one place (`src/exit.rs`).

use std::path::PathBuf;

/// Everything that can go wrong loading a domain folder, running a plan or recording it.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A file could not be read.
    #[error("cannot read {path}")]
    Read {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },

    /// A text file holds bytes that are not UTF-8.
    #[error("{}:{}:{}: not UTF-8 text (byte {})", path.display(), .at.line, .at.column, .at.offset)]
    NotUtf8 {
        /// The file.
        path: PathBuf,
        /// Where the first invalid byte is.
        at: located_text::NotUtf8,
    },

    /// The live view could not listen on its address (taken, not this machine's, malformed).
    #[error("--live {addr}: cannot listen there")]
    Live {
        /// The address asked for, `127.0.0.1:8765`.
        addr: String,
        /// Why.
        #[source]
        source: std::io::Error,
    },

    /// A file could not be written.
    #[error("cannot write {path}")]
    Write {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },

    /// A YAML file (`skills.yaml`, `perception.yaml`) does not parse into its shape, or nests
    /// flow collections deeper than any of its shapes can hold (refused before parsing, which
    /// would take time quadratic in the depth).
    #[error("{}:{}:{}: {}", path.display(), .error.place.line, .error.place.column, .error.message)]
    Yaml {
        /// The file.
        path: PathBuf,
        /// Where and what (line 0 when the parser gave no place).
        error: located_text::YamlError,
    },

    /// A configuration file parses but says something impossible (an unknown parameter, a
    /// predicate with no rule, a negative time-out).
    #[error("{}: {message}", at_column(.path, *.line, *.column))]
    Config {
        /// The file.
        path: PathBuf,
        /// The 1-based line, 0 when the place is the whole file or unknown.
        line: usize,
        /// The 1-based column, 0 when only the line is known.
        column: usize,
        /// What is wrong, and what was expected.
        message: String,
    },

    /// A file a domain folder should hold is not there (the domain, `skills.yaml`,
    /// `perception.yaml`, the scene): it names what was looked for, and where.
    #[error(transparent)]
    Missing(#[from] crate::domain_folder::MissingFile),

    /// An action schema of the domain has no entry in `skills.yaml`.
    #[error(
        "{path}: action `{action}` has no skill binding (add an entry `{action}:` under `actions:`)"
    )]
    MissingBinding {
        /// `skills.yaml`.
        path: PathBuf,
        /// The unbound action.
        action: String,
    },

    /// An action named on the command line that has no skill to learn.
    #[error(
        "{path}: cannot learn a skill for action `{action}`: {why} (actions learned from demos: {known})"
    )]
    UnknownAction {
        /// `skills.yaml`.
        path: PathBuf,
        /// The action asked for.
        action: String,
        /// Why it has no skill to learn.
        why: String,
        /// The actions that do.
        known: String,
    },

    /// A learned skill's variables (high-level states, effects) do not match its binding.
    #[error("{path}: action `{action}` is bound to skill `{skill}`, but {message}")]
    BindingMismatch {
        /// `skills.yaml`.
        path: PathBuf,
        /// The action.
        action: String,
        /// The skill it is bound to.
        skill: String,
        /// What differs.
        message: String,
    },

    /// The scene lacks an object the problem names, or its observed facts contradict `:init`.
    #[error("the scene {scene} does not match the problem {problem}: {message}")]
    SceneMismatch {
        /// The scene file.
        scene: PathBuf,
        /// The problem file.
        problem: PathBuf,
        /// What differs.
        message: String,
    },

    /// The world a run observes contradicts the problem's `:init`, settled over several
    /// observations (so not sensor noise): the files may be right, the world is not as the
    /// problem says (something moved, a robot in another room).
    #[error(
        "the world does not match the problem {}: {message} (settled over {readings} observations)",
        problem.display()
    )]
    WorldMismatch {
        /// The problem file.
        problem: PathBuf,
        /// The observations settled over.
        readings: usize,
        /// What differs.
        message: String,
    },

    /// The domain or problem file is wrong (the planner's error carries file, line and column).
    #[error(transparent)]
    Planner(Box<planner::Error>),

    /// Planning from the observed facts ended without a plan (the initial plan of a run, or the
    /// plan `initial_plan` asks for); a replan that finds none ends the run instead.
    #[error(transparent)]
    Monitor(#[from] crate::monitor::MonitorError),

    /// A step of a plan given to the executor (`--force-plan`, an action cycle) cannot be
    /// executed as written.
    #[error("{file}step `{step}`: {why}", file = .file.as_ref().map(|f| format!("{}: ", f.display())).unwrap_or_default())]
    Step {
        /// The plan file, when the step comes from one.
        file: Option<PathBuf>,
        /// The step as written.
        step: String,
        /// What is wrong with it.
        why: String,
    },

    /// An in-world evaluation found no start where the step's preconditions hold
    /// ([`crate::Executor::evaluate_step`]).
    #[error(
        "step `{step}`: no start within {draws} draws (±{spread} m around its demonstrated \
         starts) satisfies its preconditions"
    )]
    NoStart {
        /// The step.
        step: String,
        /// Draws tried for one attempt.
        draws: usize,
        /// The spread of the draws, metres.
        spread: f64,
        /// Why the last draw did not apply.
        #[source]
        source: crate::monitor::MonitorError,
    },

    /// A skill could not be read, learned or loaded.
    #[error("skill `{skill}`")]
    Skill {
        /// The skill's name.
        skill: String,
        /// The skills library's error (it names the demo or skill file).
        #[source]
        source: skills::Error,
    },

    /// The demos folder of a binding's skill does not exist.
    #[error(
        "{}: action `{action}` is bound to skill `{skill}`, whose demonstrations folder {dir} \
         does not exist (record demos there, or set `demos:` in the binding)", at(.path, *.line), dir = .dir.display()
    )]
    MissingDemos {
        /// `skills.yaml`.
        path: PathBuf,
        /// The line of the action's entry (0 when it cannot be found).
        line: usize,
        /// The action.
        action: String,
        /// Its skill.
        skill: String,
        /// The folder looked for.
        dir: PathBuf,
    },

    /// A skill's demos folder holds no demonstration.
    #[error("skill `{skill}`: no demonstrations (*.mcap or *.csv) in {dir}")]
    NoDemos {
        /// The skill's name.
        skill: String,
        /// The folder.
        dir: PathBuf,
    },

    /// A ROS 2 bag among the demonstrations cannot be read as one: no effect label for it, or
    /// no bag reader.
    #[error("{path}: {why}")]
    Bag {
        /// The bag.
        path: PathBuf,
        /// What is missing.
        why: String,
    },

    /// A ROS 2 bag among the demonstrations does not decode (the bag reader's error names the
    /// channel or `robot.yaml`'s line).
    #[error("ROS 2 bag {path}")]
    BagRead {
        /// The bag.
        path: PathBuf,
        /// The bag reader's error.
        #[source]
        source: Box<dyn std::error::Error + Send + Sync>,
    },

    /// The scene or perturbation file is wrong.
    #[error(transparent)]
    Sim(Box<sim::Error>),

    /// The recording could not be written.
    #[error("recording {path}")]
    Record {
        /// The MCAP file.
        path: PathBuf,
        /// The MCAP writer's error.
        #[source]
        source: RecordError,
    },

    /// The plot could not be drawn.
    #[error("plot {path}: {message}")]
    Plot {
        /// The SVG file.
        path: PathBuf,
        /// The drawing backend's message (plotters' errors are generic over the backend).
        message: String,
    },

    /// The robot could not observe or obey during a run (the arm was told to stop).
    #[error(transparent)]
    Robot(#[from] crate::robot::RobotError),

    /// `planner experiment NAME` names no experiment.
    #[error(
        "unknown experiment `{0}` (expected heat-croissant, maze1, maze2 or perturbation-tests)"
    )]
    UnknownExperiment(String),

    /// A shard that cannot be (`--shard 0/3`, `3/2`).
    #[error(transparent)]
    Shard(#[from] crate::shard::ShardError),

    /// Shards' results that do not merge (not a shard's JSON, shards of different experiments,
    /// a run missing or twice).
    #[error(transparent)]
    Merge(Box<crate::shard_results::MergeError>),
}

impl From<crate::shard_results::MergeError> for Error {
    fn from(error: crate::shard_results::MergeError) -> Self {
        Self::Merge(Box::new(error))
    }
}

/// `file:line:column`, `file:line` when the column is unknown (0), `file` when the line is too.
fn at_column(path: &std::path::Path, line: usize, column: usize) -> String {
    if column == 0 { at(path, line) } else { format!("{}:{line}:{column}", path.display()) }
}

/// `file:line`, or `file` when the line is unknown (0).
fn at(path: &std::path::Path, line: usize) -> String {
    if line == 0 { path.display().to_string() } else { format!("{}:{line}", path.display()) }
}

/// What went wrong writing a recording.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RecordError {
    /// The MCAP writer failed.
    #[error(transparent)]
    Mcap(#[from] mcap::McapError),
    /// A message did not serialise.
    #[error(transparent)]
    Json(#[from] serde_json::Error),
}

impl Error {
    /// A YAML error of `path`, at its place.
    pub(crate) fn yaml(path: &std::path::Path, source: located_text::YamlError) -> Self {
        Self::Yaml { path: path.to_path_buf(), error: source }
    }

    pub(crate) fn config(path: &std::path::Path, message: impl Into<String>) -> Self {
        Self::config_at(path, 0, message)
    }

    pub(crate) fn config_at(
        path: &std::path::Path,
        line: usize,
        message: impl Into<String>,
    ) -> Self {
        Self::Config { path: path.to_path_buf(), line, column: 0, message: message.into() }
    }

    /// A configuration error at a place the parser found ([`located_text::locate`]).
    pub(crate) fn config_at_place(
        path: &std::path::Path,
        place: Option<located_text::Place>,
        message: impl Into<String>,
    ) -> Self {
        let place = place.unwrap_or_default();
        let message = message.into();
        Self::Config { path: path.to_path_buf(), line: place.line, column: place.column, message }
    }

    pub(crate) fn skill(skill: &str, source: skills::Error) -> Self {
        Self::Skill { skill: skill.to_string(), source }
    }

    /// A step given to the executor that cannot be executed as written.
    pub(crate) fn step(step: impl ToString, why: impl Into<String>) -> Self {
        Self::Step { file: None, step: step.to_string(), why: why.into() }
    }
}

impl From<planner::Error> for Error {
    fn from(error: planner::Error) -> Self {
        Self::Planner(Box::new(error))
    }
}

impl From<sim::Error> for Error {
    fn from(error: sim::Error) -> Self {
        Self::Sim(Box::new(error))
    }
}

/// The executor's result type.
pub type Result<T, E = Error> = std::result::Result<T, E>;
