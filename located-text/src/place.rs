//! A place in a text: line and column for people, the byte offset for programs.

/// A place in a text. Lines and columns count from 1, columns in characters; 0 for both (and
/// offset 0) means the place is not known.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Place {
    /// The line, from 1.
    pub line: usize,
    /// The column, from 1, in characters.
    pub column: usize,
    /// The byte offset in the text.
    pub offset: usize,
}

impl Place {
    /// The place of byte `offset` of `text` (clamped to the text's end, and back to the start
    /// of a character).
    pub fn of(text: &str, offset: usize) -> Self {
        let mut offset = offset.min(text.len());
        while !text.is_char_boundary(offset) {
            offset -= 1;
        }
        let before = &text[..offset];
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        Self {
            line: before.matches('\n').count() + 1,
            column: before[line_start..].chars().count() + 1,
            offset,
        }
    }

    /// The place at 1-based `line` and `column` (in characters) of `text`; `None` past its end.
    pub fn at(text: &str, line: usize, column: usize) -> Option<Self> {
        let line_start = if line <= 1 {
            0
        } else {
            text.match_indices('\n').nth(line - 2).map(|(i, _)| i + 1)?
        };
        let offset = text[line_start..]
            .char_indices()
            .nth(column.saturating_sub(1))
            .map_or(text.len(), |(i, _)| line_start + i);
        Some(Self { line: line.max(1), column: column.max(1), offset })
    }

    /// Whether the place is known.
    pub fn is_known(&self) -> bool {
        self.line > 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn offsets_and_lines_agree_both_ways() {
        let text = "a: 1\né: [2,\n  3]\n";
        for offset in [0, 3, 5, 9, 14, text.len()] {
            let place = Place::of(text, offset);
            assert_eq!(Place::at(text, place.line, place.column).map(|p| p.offset), Some(offset));
        }
        assert_eq!(Place::of(text, 6), Place { line: 2, column: 1, offset: 5 }, "inside `é`");
        assert_eq!(Place::of(text, 8), Place { line: 2, column: 3, offset: 8 });
        assert_eq!(Place::at(text, 9, 1), None);
    }
}
