//! Reading the executor's text files (`skills.yaml`, `perception.yaml`, the problem) so that every
//! error names its place: bytes that are not UTF-8 by line and column, and the entries of a YAML
//! mapping by the line they open on (YAML values carry no spans after parsing).

use std::path::Path;

use crate::error::{Error, Result};

/// The file's text; invalid UTF-8 is an [`Error::NotUtf8`] at the first bad byte.
pub(crate) fn read_text(path: &Path) -> Result<String> {
    let bytes =
        std::fs::read(path).map_err(|source| Error::Read { path: path.to_path_buf(), source })?;
    String::from_utf8(bytes).map_err(|e| {
        let good = &e.as_bytes()[..e.utf8_error().valid_up_to()];
        let line = 1 + good.iter().filter(|&&b| b == b'\n').count();
        let column = 1 + good.iter().rev().take_while(|&&b| b != b'\n').count();
        Error::NotUtf8 { path: path.to_path_buf(), line, column }
    })
}

/// The 1-based line where `key:` opens an indented entry of the file (as under `actions:` or
/// `predicates:`); 0 when no line does.
pub(crate) fn entry_line(text: &str, key: &str) -> usize {
    text.lines()
        .position(|l| {
            let t = l.trim_start();
            l.len() > t.len() && t.strip_prefix(key).is_some_and(|rest| rest.starts_with(':'))
        })
        .map_or(0, |i| i + 1)
}
