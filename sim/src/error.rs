//! The one error type of the `sim` crate.

use std::path::{Path, PathBuf};

/// Everything that can go wrong in `sim`: reading a scene or perturbation file, a value that makes
/// no sense, a demonstration that cannot be recorded.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A file could not be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating system's error.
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

    /// The YAML does not parse, or does not have the expected fields (unknown key, wrong type).
    #[error("{origin}:{line}:{column}: {message}")]
    Yaml {
        /// The scene or schedule file (or the name given to inline text).
        origin: String,
        /// The line, from 1.
        line: usize,
        /// The column, from 1.
        column: usize,
        /// What is wrong.
        message: String,
    },

    /// A value of an object (or of the scene, when `object` is empty) is impossible.
    #[error("{origin}:{line}: {}{message}", object_prefix(object))]
    InvalidValue {
        /// The scene or schedule file (or the name given to inline text).
        origin: String,
        /// The line, from 1 (0: the scene as a whole).
        line: usize,
        /// The object's name (empty: the scene's own values).
        object: String,
        /// What is wrong.
        message: String,
    },

    /// A name refers to an object the scene does not have.
    #[error(
        "{origin}:{line}: {referrer} refers to `{name}`, which the scene does not have (it has: {known})"
    )]
    UnknownObject {
        /// The scene or schedule file (or the name given to inline text).
        origin: String,
        /// The line, from 1.
        line: usize,
        /// What refers to it.
        referrer: String,
        /// The name not found.
        name: String,
        /// The names there are, comma separated.
        known: String,
    },

    /// Two objects occupy the same space.
    #[error("{origin}:{line}: object `{first}` overlaps object `{second}` (line {second_line})")]
    Overlap {
        /// The scene or schedule file (or the name given to inline text).
        origin: String,
        /// The line, from 1.
        line: usize,
        /// The first object.
        first: String,
        /// The object it overlaps.
        second: String,
        /// The second object's line.
        second_line: usize,
    },

    /// An object the robot must reach lies beyond the arm's reach.
    #[error(
        "{origin}:{line}: object `{object}` is {distance:.3} m from the shoulder, beyond the arm's reach of {reach:.3} m"
    )]
    OutOfReach {
        /// The scene or schedule file (or the name given to inline text).
        origin: String,
        /// The line, from 1.
        line: usize,
        /// The object's name (empty: the scene's own values).
        object: String,
        /// Its distance from the shoulder, metres.
        distance: f64,
        /// The arm's reach, metres.
        reach: f64,
    },

    /// A named perturbation schedule or demonstrated skill that does not exist.
    #[error("no {what} named `{name}` (known: {known})")]
    UnknownName {
        /// What kind of name (`perturbation schedule`, `demonstrable skill`).
        what: &'static str,
        /// The name given.
        name: String,
        /// The names there are, comma separated.
        known: String,
    },

    /// A parameter given to the crate (not read from a file) is outside its documented range.
    #[error("{parameter} = {value}, expected {expected}")]
    OutOfRange {
        /// The parameter (`count` of [`demonstrate`](crate::demonstrator::demonstrate), ...).
        parameter: &'static str,
        /// The value given.
        value: String,
        /// The range it must lie in.
        expected: String,
    },

    /// The scene lacks what a demonstration needs.
    #[error("cannot demonstrate `{skill}` in scene `{scene}`: {reason}")]
    Demonstrator {
        /// The skill.
        skill: String,
        /// The scene's name.
        scene: String,
        /// What is wrong.
        reason: String,
    },

    /// A recorded demonstration failed to produce its effect in the world (a bug in the teacher or
    /// a scene the teacher cannot handle).
    #[error("demonstration {index} of `{skill}` did not produce its effect: {reason}")]
    DemonstrationFailed {
        /// The skill.
        skill: String,
        /// The demonstration's index.
        index: usize,
        /// What is wrong.
        reason: String,
    },

    /// The skills crate refused the recorded demonstration or could not write it.
    #[error(transparent)]
    Skills(#[from] skills::Error),
}

fn object_prefix(object: &str) -> String {
    if object.is_empty() { String::new() } else { format!("object `{object}`: ") }
}

impl Error {
    /// The text of `path`; bytes that are not UTF-8 are refused at their place.
    pub(crate) fn read_text(path: &Path) -> Result<String, Self> {
        located_text::read(path).map_err(|e| match e {
            located_text::ReadError::Io(source) => Error::Io { path: path.to_owned(), source },
            located_text::ReadError::NotUtf8(source) => {
                Error::NotUtf8 { path: path.to_owned(), at: source }
            }
        })
    }

    /// A YAML error of `origin`, at its place.
    pub(crate) fn yaml(origin: &str, err: located_text::YamlError) -> Self {
        let place = err.place;
        Error::Yaml {
            origin: origin.to_owned(),
            line: place.line,
            column: place.column,
            message: err.message,
        }
    }
}
