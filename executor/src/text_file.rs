//! Reading the executor's text files (`skills.yaml`, `perception.yaml`, the problem) through the
//! workspace's one text reader ([`located_text`]), so that bytes that are not UTF-8 are refused at
//! their line, column and offset.

use std::path::Path;

use crate::error::{Error, Result};

/// The file's text; invalid UTF-8 is an [`Error::NotUtf8`] at the first bad byte.
pub(crate) fn read_text(path: &Path) -> Result<String> {
    located_text::read(path).map_err(|e| match e {
        located_text::ReadError::Io(source) => Error::Read { path: path.to_path_buf(), source },
        located_text::ReadError::NotUtf8(source) => {
            Error::NotUtf8 { path: path.to_path_buf(), at: source }
        }
    })
}
