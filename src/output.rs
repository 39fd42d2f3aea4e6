//! Standard output of every command. Rust ignores SIGPIPE, so a reader that goes away
//! (`planner plan … | head`) turns each later write into a `BrokenPipe` error: that error ends the
//! command quietly with exit 0, as a Unix tool ends on SIGPIPE. Any other write error is reported.

use std::fmt::Display;
use std::io::Write;
use std::path::Path;

use crate::exit::{Exit, Failure};

/// Writes `text` to standard output.
pub fn print(text: impl Display) -> Result<(), Failure> {
    let mut out = std::io::stdout().lock();
    write!(out, "{text}").and_then(|()| out.flush()).map_err(failure)
}

/// Writes `text` and a newline to standard output.
pub fn println(text: impl Display) -> Result<(), Failure> {
    print(format_args!("{text}\n"))
}

fn failure(error: std::io::Error) -> Failure {
    if error.kind() == std::io::ErrorKind::BrokenPipe {
        Failure::quiet(Exit::Success)
    } else {
        Failure::new(
            Exit::Internal,
            miette::Report::from_err(error).wrap_err("cannot write to standard output"),
        )
    }
}

/// `value` as pretty JSON, for `--json` output. serde_json fails only on a value it cannot
/// represent (a map with non-string keys): a bug, exit 35.
pub fn json<T: serde::Serialize>(value: &T) -> Result<String, Failure> {
    serde_json::to_string_pretty(value).map_err(|e| {
        Failure::new(Exit::Internal, miette::Report::from_err(e).wrap_err("cannot print JSON"))
    })
}

/// Refuses an output path that names one of the command's inputs (exit 36): `planner run P
/// --record P` must not destroy the problem it runs.
pub fn refuse_overwriting(output: &Path, inputs: &[&Path]) -> Result<(), Failure> {
    let same = |input: &Path| match (std::fs::canonicalize(output), std::fs::canonicalize(input)) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    };
    match inputs.iter().find(|input| same(input)) {
        Some(input) => Err(Failure::config(format!(
            "the output {} is an input file of this command ({}); writing it would destroy it, \
             expected another path",
            output.display(),
            input.display()
        ))),
        None => Ok(()),
    }
}

/// Writes `bytes` to `path` through a temporary file in the same folder, renamed into place
/// only once it is complete ([`executor::pending_file::PendingFile::write`], the rule recordings and skill
/// caches follow too), so that a failed write (a full disk) never leaves a truncated or emptied
/// `path`. A failure exits 31, as every command's unwritable output does.
pub fn write_atomically(path: &Path, bytes: impl AsRef<[u8]>) -> Result<(), Failure> {
    executor::pending_file::PendingFile::write(path, bytes.as_ref())?;
    Ok(())
}
