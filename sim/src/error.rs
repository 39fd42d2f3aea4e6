//! The one error type of the `sim` crate.

use std::path::PathBuf;

/// Everything that can go wrong in `sim`: reading a scene or perturbation file, a value that makes
/// no sense, a demonstration that cannot be recorded.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A file could not be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },

    /// The YAML does not parse, or does not have the expected fields (unknown key, wrong type).
    #[error("{origin}:{line}:{column}: {message}")]
    Yaml { origin: String, line: usize, column: usize, message: String },

    /// A value of an object (or of the scene, when `object` is empty) is impossible.
    #[error("{origin}:{line}: {}{message}", object_prefix(object))]
    InvalidValue { origin: String, line: usize, object: String, message: String },

    /// A name refers to an object the scene does not have.
    #[error(
        "{origin}:{line}: {referrer} refers to `{name}`, which the scene does not have (it has: {known})"
    )]
    UnknownObject { origin: String, line: usize, referrer: String, name: String, known: String },

    /// Two objects occupy the same space.
    #[error("{origin}:{line}: object `{first}` overlaps object `{second}` (line {second_line})")]
    Overlap { origin: String, line: usize, first: String, second: String, second_line: usize },

    /// An object the robot must reach lies beyond the arm's reach.
    #[error(
        "{origin}:{line}: object `{object}` is {distance:.3} m from the shoulder, beyond the arm's reach of {reach:.3} m"
    )]
    OutOfReach { origin: String, line: usize, object: String, distance: f64, reach: f64 },

    /// A named perturbation schedule or demonstrated skill that does not exist.
    #[error("no {what} named `{name}` (known: {known})")]
    UnknownName { what: &'static str, name: String, known: String },

    /// A parameter given to the crate (not read from a file) is outside its documented range.
    #[error("{parameter} = {value}, expected {expected}")]
    OutOfRange {
        /// The parameter (`count` of [`demonstrate`](crate::demonstrate), ...).
        parameter: &'static str,
        /// The value given.
        value: String,
        /// The range it must lie in.
        expected: String,
    },

    /// The scene lacks what a demonstration needs.
    #[error("cannot demonstrate `{skill}` in scene `{scene}`: {reason}")]
    Demonstrator { skill: String, scene: String, reason: String },

    /// A recorded demonstration failed to produce its effect in the world (a bug in the teacher or
    /// a scene the teacher cannot handle).
    #[error("demonstration {index} of `{skill}` did not produce its effect: {reason}")]
    DemonstrationFailed { skill: String, index: usize, reason: String },

    /// The skills crate refused the recorded demonstration or could not write it.
    #[error(transparent)]
    Skills(#[from] skills::Error),
}

fn object_prefix(object: &str) -> String {
    if object.is_empty() { String::new() } else { format!("object `{object}`: ") }
}

impl Error {
    /// A YAML error from the parser, located in `origin`.
    pub(crate) fn yaml(origin: &str, err: &serde_yaml::Error) -> Self {
        let (line, column) = err.location().map(|l| (l.line(), l.column())).unwrap_or((0, 0));
        // The parser's message repeats the location at its end; keep only the description.
        let message = err.to_string();
        let message = match message.rfind(" at line ") {
            Some(cut) => message[..cut].to_owned(),
            None => message,
        };
        Error::Yaml { origin: origin.to_owned(), line, column, message }
    }
}
