//! A file as UTF-8 text, invalid bytes refused at their place.

use std::path::Path;

/// Bytes that are not UTF-8, at the first invalid byte.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("not UTF-8 text: line {line}, column {column} (byte {offset}) starts an invalid sequence")]
pub struct NotUtf8 {
    /// The line of the first invalid byte, from 1.
    pub line: usize,
    /// Its column, from 1, in characters (the invalid byte counts as the next one).
    pub column: usize,
    /// Its byte offset.
    pub offset: usize,
}

/// Why a file could not be read as text. Its message names no file: each caller's error does.
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    /// The operating system refused the read.
    #[error(transparent)]
    Io(#[from] std::io::Error),
    /// The bytes are not UTF-8.
    #[error(transparent)]
    NotUtf8(#[from] NotUtf8),
}

/// The text of `path`.
///
/// # Errors
/// [`ReadError::Io`] when it cannot be read, [`ReadError::NotUtf8`] at the first invalid byte.
pub fn read(path: &Path) -> Result<String, ReadError> {
    Ok(utf8(std::fs::read(path)?)?)
}

/// `bytes` as text, without a copy.
///
/// # Errors
/// [`NotUtf8`] at the first invalid byte.
pub fn utf8(bytes: Vec<u8>) -> Result<String, NotUtf8> {
    String::from_utf8(bytes).map_err(|e| {
        let offset = e.utf8_error().valid_up_to();
        // The bytes before `offset` are valid: the conversion cannot fail.
        let good = std::str::from_utf8(&e.as_bytes()[..offset]).unwrap_or_default();
        let place = crate::Place::of(good, offset);
        NotUtf8 { line: place.line, column: place.column, offset }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_invalid_byte_is_placed() {
        let err = utf8(b"name: x\nat: [\xc3\xa9, \xff]\n".to_vec()).expect_err("0xff");
        assert_eq!(err, NotUtf8 { line: 2, column: 9, offset: 17 });
        assert!(err.to_string().contains("line 2, column 9 (byte 17)"), "{err}");
        assert_eq!(utf8(b"ok\n".to_vec()).as_deref(), Ok("ok\n"));
    }

    #[test]
    fn a_missing_file_is_an_io_error() {
        let err = read(Path::new("/nonexistent/located-text")).expect_err("no file");
        assert!(matches!(err, ReadError::Io(_)), "{err:?}");
    }
}
