//! The exceptions of `is2l`: one class per exit code of the CLI (docs/cli.md), each carrying
//! `code` (the same number `planner` exits with for the same failure, from
//! [`executor::exit`]) and, where the error names a place, `file`, `line` and `column`.
//!
//! ```text
//! Is2lError                       any failure of is2l; .code, .file, .line, .column
//! ├── InputError          31      a bad input: PDDL, YAML, demonstration, skill, scene, plan
//! ├── UnsupportedError    34      a feature not supported (a PDDL requirement, a file version)
//! ├── InternalError       35      a bug in is2l
//! ├── ConfigError         36      arguments that do not go together or name nothing
//! ├── NoPlanError         11 12 22 23  no plan: unsolvable, incomplete, out of memory or time
//! ├── RobotError          40      the robot failed (a Python robot's own exception is its cause)
//! └── WorldMismatchError  41      the observed world contradicts the problem's :init
//! ```
//! A stop Ctrl-C asked for is `KeyboardInterrupt`, as everywhere in Python.

use executor::exit::Exit;
use pyo3::create_exception;
use pyo3::exceptions::{PyException, PyKeyboardInterrupt};
use pyo3::prelude::*;

create_exception!(
    is2l,
    Is2lError,
    PyException,
    "Any failure of is2l: `code` is the CLI's exit code for it; `file`, `line`, `column` where the error names a place (else None)."
);
create_exception!(
    is2l,
    InputError,
    Is2lError,
    "A bad input (code 31): PDDL, YAML, a demonstration, a skill, scene or plan file."
);
create_exception!(
    is2l,
    UnsupportedError,
    Is2lError,
    "A feature is2l does not support (code 34): a PDDL requirement, a file version."
);
create_exception!(is2l, InternalError, Is2lError, "A bug in is2l (code 35).");
create_exception!(
    is2l,
    ConfigError,
    Is2lError,
    "Arguments that do not go together or name nothing (code 36)."
);
create_exception!(
    is2l,
    NoPlanError,
    Is2lError,
    "No plan (code 11 unsolvable, 12 incomplete, 22 out of memory, 23 out of time); `outcome` names which."
);
create_exception!(
    is2l,
    RobotError,
    Is2lError,
    "The robot failed during a run (code 40); a Python robot's own exception is the cause."
);
create_exception!(
    is2l,
    WorldMismatchError,
    Is2lError,
    "The observed world contradicts the problem's :init (code 41)."
);

/// Adds the exception classes to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("Is2lError", py.get_type::<Is2lError>())?;
    m.add("InputError", py.get_type::<InputError>())?;
    m.add("UnsupportedError", py.get_type::<UnsupportedError>())?;
    m.add("InternalError", py.get_type::<InternalError>())?;
    m.add("ConfigError", py.get_type::<ConfigError>())?;
    m.add("NoPlanError", py.get_type::<NoPlanError>())?;
    m.add("RobotError", py.get_type::<RobotError>())?;
    m.add("WorldMismatchError", py.get_type::<WorldMismatchError>())?;
    Ok(())
}

/// Where an error is: a file, and a line and column when known (1-based).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Place {
    pub file: String,
    pub line: Option<usize>,
    pub column: Option<usize>,
}

/// The exception of `code`, its message `message`, placed at `place`.
pub fn raise(code: Exit, message: String, place: Option<Place>) -> PyErr {
    let err = match code {
        Exit::Interrupted | Exit::Terminated => return PyKeyboardInterrupt::new_err(message),
        Exit::Input => InputError::new_err(message),
        Exit::Unsupported => UnsupportedError::new_err(message),
        Exit::Config => ConfigError::new_err(message),
        Exit::Unsolvable | Exit::Incomplete | Exit::OutOfMemory | Exit::OutOfTime => {
            NoPlanError::new_err(message)
        }
        Exit::Robot => RobotError::new_err(message),
        Exit::WorldMismatch => WorldMismatchError::new_err(message),
        Exit::Internal | Exit::Success | Exit::Negative | Exit::Usage => {
            InternalError::new_err(message)
        }
    };
    Python::attach(|py| {
        let value = err.value(py);
        // Setting attributes on a fresh exception object cannot fail but for memory.
        let _ = value.setattr("code", code as u8);
        let _ = value.setattr("file", place.as_ref().map(|p| p.file.clone()));
        let _ = value.setattr("line", place.as_ref().and_then(|p| p.line));
        let _ = value.setattr("column", place.as_ref().and_then(|p| p.column));
    });
    err
}

/// A bug in is2l (code 35).
pub fn internal(message: String) -> PyErr {
    raise(Exit::Internal, message, None)
}

/// Arguments that make no sense (code 36).
pub fn config(message: impl std::fmt::Display) -> PyErr {
    raise(Exit::Config, message.to_string(), None)
}

/// A planner error, with the source snippet the CLI prints (no colours).
pub fn from_planner(error: &planner::Error) -> PyErr {
    let mut message = String::new();
    let handler =
        miette::GraphicalReportHandler::new_themed(miette::GraphicalTheme::unicode_nocolor());
    if handler.render_report(&mut message, error).is_err() {
        message = error.to_string();
    }
    let place = match (error.location(), error) {
        (Some(l), _) => Some(Place { file: l.file, line: Some(l.line), column: Some(l.column) }),
        // A file that cannot be read is named, with no place in it.
        (None, planner::Error::Io { path, .. }) => {
            Some(Place { file: path.display().to_string(), line: None, column: None })
        }
        (None, _) => None,
    };
    raise(executor::exit::of_planner(error), message.trim_end().to_owned(), place)
}

/// A skills error (demonstration and skill files name their file, line or record).
pub fn from_skills(error: &skills::Error) -> PyErr {
    let message = chain(error);
    let place = place_in(&message);
    raise(executor::exit::of_skills(error), message, place)
}

/// An executor error, with the code the CLI exits with for it.
pub fn from_executor(error: &executor::Error) -> PyErr {
    if let executor::Error::Planner(e) = error {
        return from_planner(e);
    }
    let message = chain(error);
    let place = place_in(&message);
    raise(executor::exit::of_executor(error), message, place)
}

/// The error and its causes, `: `-separated, as the CLI prints them on one line.
fn chain(error: &dyn std::error::Error) -> String {
    let mut text = error.to_string();
    let mut cause = error.source();
    while let Some(c) = cause {
        let more = c.to_string();
        if !text.contains(&more) {
            text.push_str(": ");
            text.push_str(&more);
        }
        cause = c.source();
    }
    text
}

/// The place an error message starts with, `file:line:column: ` or `file:line: ` as every
/// library of the workspace writes it.
fn place_in(message: &str) -> Option<Place> {
    let (head, _) = message.split_once(": ")?;
    let mut parts = head.rsplitn(3, ':');
    let last: usize = parts.next()?.parse().ok()?;
    let middle = parts.next()?;
    match (middle.parse::<usize>(), parts.next()) {
        (Ok(line), Some(file)) if !file.is_empty() => {
            Some(Place { file: file.to_owned(), line: Some(line), column: Some(last) })
        }
        _ if !middle.is_empty() => {
            Some(Place { file: middle.to_owned(), line: Some(last), column: None })
        }
        _ => None,
    }
}
