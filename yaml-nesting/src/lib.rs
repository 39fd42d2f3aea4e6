#![warn(missing_docs)]
//! A bound on how deeply a YAML text nests its flow collections (`[…]`, `{…}`), checked in one
//! linear pass before the text reaches the YAML parser.
//!
//! Why: libyaml's scanner (and `libyaml-rs`, which `yaml_serde` is built on) revisits every
//! open flow level for each token, so `[[[[…]]]]` costs time quadratic in its depth: 30,000
//! levels take seconds, 100,000 (a 500 KB file) more than half a minute, before any error is
//! reported. serde's deserializer stops at 128 levels anyway ("recursion limit exceeded"), so
//! refusing deeper flow nesting up front loses no file any loader of this workspace accepts.
//!
//! Block nesting (indentation) needs no bound here: each level costs a longer indent, so a
//! file's size grows with the square of its depth, and the scanner does not revisit block levels.
//!
//! ```
//! assert!(yaml_nesting::check("objects: [[1, 2], {a: [3]}]\n", 128).is_ok());
//! let deep = format!("x: {}{}\n", "[".repeat(200), "]".repeat(200));
//! let err = yaml_nesting::check(&deep, 128).expect_err("too deep");
//! assert_eq!((err.line, err.column), (1, 132));
//! ```

/// The bound the workspace's loaders use: serde's own recursion limit, so nothing that would
/// deserialise is refused.
pub const MAX_DEPTH: usize = 128;

/// A flow collection opened deeper than the bound.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
/// Its message gives no place: each loader reports it at its file, line and column.
#[error("flow collections (`[` and `{{`) nest deeper than {limit} levels")]
pub struct TooDeep {
    /// The line of the opening bracket past the bound, from 1.
    pub line: usize,
    /// Its column, from 1, in characters.
    pub column: usize,
    /// Its byte offset in the text.
    pub offset: usize,
    /// The bound.
    pub limit: usize,
}

/// Checks that no flow collection of `text` opens more than `limit` levels deep.
///
/// Brackets inside quoted scalars, comments and block scalars (`|`, `>`) are not collections
/// and do not count; outside a flow collection, a bracket counts only where a value starts (at
/// the start of a line, after `- `, `? ` or `: `), as the YAML grammar has it. The pass is
/// linear in the text and allocates nothing.
///
/// # Errors
/// [`TooDeep`] at the first bracket past the bound.
pub fn check(text: &str, limit: usize) -> Result<(), TooDeep> {
    let mut scan = Scan { bytes: text.as_bytes(), at: 0 };
    let mut depth = 0usize;
    // In block context: whether the next non-blank byte starts a value.
    let mut value_start = true;
    // The indentation of the line being read, for block scalars.
    let mut line_indent = 0usize;
    while let Some(byte) = scan.peek() {
        match byte {
            b'\n' => {
                scan.at += 1;
                line_indent = scan.indent();
                value_start = true;
            }
            b' ' | b'\t' | b'\r' => scan.at += 1,
            b'#' if scan.after_blank() => scan.skip_line(),
            b'[' | b'{' if depth > 0 || value_start => {
                depth += 1;
                if depth > limit {
                    return Err(scan.too_deep(text, limit));
                }
                scan.at += 1;
                value_start = true;
            }
            b']' | b'}' if depth > 0 => {
                depth -= 1;
                scan.at += 1;
                value_start = false;
            }
            b'"' | b'\'' if value_start => {
                scan.skip_quoted(byte);
                value_start = false;
            }
            b'|' | b'>' if depth == 0 && value_start => {
                scan.skip_block_scalar(line_indent);
                value_start = true;
            }
            b',' if depth > 0 => {
                scan.at += 1;
                value_start = true;
            }
            b'-' | b'?' | b':' if scan.next_is_blank() || (depth > 0 && byte == b':') => {
                scan.at += 1;
                value_start = true;
            }
            _ => {
                scan.at += 1;
                value_start = false;
            }
        }
    }
    Ok(())
}

/// A cursor over the text's bytes. YAML's indicators are ASCII, so bytes suffice; multi-byte
/// characters only ever land in the `_` arm.
struct Scan<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl Scan<'_> {
    fn peek(&self) -> Option<u8> {
        self.bytes.get(self.at).copied()
    }

    fn next_is_blank(&self) -> bool {
        self.bytes.get(self.at + 1).is_none_or(|b| matches!(b, b' ' | b'\t' | b'\r' | b'\n'))
    }

    fn after_blank(&self) -> bool {
        self.at == 0 || matches!(self.bytes[self.at - 1], b' ' | b'\t' | b'\n' | b'\r')
    }

    /// The spaces at the current position (a line start).
    fn indent(&self) -> usize {
        self.bytes[self.at..].iter().take_while(|&&b| b == b' ').count()
    }

    fn skip_line(&mut self) {
        while self.peek().is_some_and(|b| b != b'\n') {
            self.at += 1;
        }
    }

    /// Past the closing quote (`''` inside single quotes and `\"` inside double quotes are
    /// escapes), or to the end of an unterminated scalar, which the parser then reports.
    fn skip_quoted(&mut self, quote: u8) {
        self.at += 1;
        while let Some(b) = self.peek() {
            self.at += 1;
            if quote == b'"' && b == b'\\' {
                self.at += 1;
            } else if b == quote {
                if quote == b'\'' && self.peek() == Some(b'\'') {
                    self.at += 1;
                } else {
                    return;
                }
            }
        }
    }

    /// Past a block scalar's lines: those more indented than the line that opened it, and
    /// blank lines among them. Stops at the newline before the first line that is not.
    fn skip_block_scalar(&mut self, parent_indent: usize) {
        self.skip_line();
        while self.peek() == Some(b'\n') {
            let line_start = self.at + 1;
            let rest = &self.bytes[line_start.min(self.bytes.len())..];
            let indent = rest.iter().take_while(|&&b| b == b' ').count();
            let blank = rest.get(indent).is_none_or(|&b| b == b'\n' || b == b'\r');
            if !(blank || indent > parent_indent) {
                return;
            }
            self.at = line_start;
            self.skip_line();
        }
    }

    fn too_deep(&self, text: &str, limit: usize) -> TooDeep {
        let before = &text[..self.at];
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        TooDeep {
            line: before.matches('\n').count() + 1,
            column: before[line_start..].chars().count() + 1,
            offset: self.at,
            limit,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn nested(depth: usize) -> String {
        format!("a: {}{}\n", "[".repeat(depth), "]".repeat(depth))
    }

    #[test]
    fn the_bound_is_inclusive() {
        assert!(check(&nested(MAX_DEPTH), MAX_DEPTH).is_ok());
        let err = check(&nested(MAX_DEPTH + 1), MAX_DEPTH).expect_err("one too deep");
        assert_eq!(
            err,
            TooDeep { line: 1, column: 4 + MAX_DEPTH, offset: 3 + MAX_DEPTH, limit: 128 }
        );
    }

    #[test]
    fn whatever_serde_accepts_passes() {
        // serde's recursion limit, reached through the deserializer: what it accepts, the check
        // accepts.
        for depth in [1, 50, 100, 126] {
            let text = nested(depth);
            let parsed: Result<serde_yaml::Value, _> = serde_yaml::from_str(&text);
            if parsed.is_ok() {
                assert!(check(&text, MAX_DEPTH).is_ok(), "depth {depth}");
            }
        }
    }

    #[test]
    fn brackets_that_are_not_collections_do_not_count() {
        let many = "[".repeat(300);
        for text in [
            format!("a: \"{many}\"\n"),
            format!("a: '{many}'\n"),
            format!("a: 'it''s {many}'\n"),
            format!("a: \"esc \\\" {many}\"\n"),
            format!("a: 1 # {many}\n"),
            format!("# {many}\n"),
            format!("a: x{many}\n"),
            format!("a: |\n  {many}\n  {many}\n\nb: 1\n"),
            format!("a: >-\n    {many}\nb: [1]\n"),
            format!("- [\"{many}\", '{many}']\n"),
        ] {
            assert!(check(&text, MAX_DEPTH).is_ok(), "{text}");
        }
    }

    #[test]
    fn collections_in_every_value_position_count() {
        let deep = format!("{}{}", "{a: ".repeat(200), "}".repeat(200));
        for text in [
            format!("{deep}\n"),
            format!("- {deep}\n"),
            format!("k: {deep}\n"),
            format!("? {deep}\n"),
            format!("a: |\n  text\nb: {deep}\n"),
            format!("x: ['q', \"r\", {deep}]\n"),
        ] {
            let err = check(&text, MAX_DEPTH).expect_err(&text);
            assert_eq!(err.limit, MAX_DEPTH);
            assert_eq!(&text.as_bytes()[err.offset..err.offset + 1], b"{");
        }
    }

    #[test]
    fn the_location_counts_lines_and_characters() {
        let text = format!("é: 1\nb:\n  - {}\n", "[".repeat(129));
        let err = check(&text, MAX_DEPTH).expect_err("too deep");
        assert_eq!((err.line, err.column), (3, 5 + 128));
    }
}
