//! The skill file's JSON layout: indented like `serde_json::to_string_pretty` down to a depth,
//! and compact below it. A skill file is mostly the networks' count tables and the demonstrations'
//! paths, long arrays of numbers that pretty printing puts one per line: the kitchen's five
//! cached skills were 46 MB that way, 7 MB compact, and `planner run` spent most of its time
//! reading them. The shallow levels (format, config, each demonstration's fields, each network)
//! stay one per line, so the file can still be read and edited by hand.

use std::io;

/// A [`serde_json::ser::Formatter`] that indents by two spaces the containers down to `depth`
/// (1: only the top level) and writes the deeper ones compact.
#[derive(Debug, Clone)]
pub(crate) struct ShallowPretty {
    depth: usize,
    /// How many containers are open.
    open: usize,
    /// Whether the innermost open container has an element yet.
    has_value: bool,
}

impl ShallowPretty {
    /// Indents containers down to `depth`.
    pub(crate) fn new(depth: usize) -> Self {
        Self { depth, open: 0, has_value: false }
    }

    /// Whether the innermost open container is laid out one element per line.
    fn pretty(&self) -> bool {
        self.open <= self.depth
    }

    fn newline_indent<W: ?Sized + io::Write>(
        &self,
        writer: &mut W,
        level: usize,
    ) -> io::Result<()> {
        writer.write_all(b"\n")?;
        for _ in 0..level {
            writer.write_all(b"  ")?;
        }
        Ok(())
    }

    fn begin<W: ?Sized + io::Write>(&mut self, writer: &mut W, bracket: &[u8]) -> io::Result<()> {
        self.open += 1;
        self.has_value = false;
        writer.write_all(bracket)
    }

    fn end<W: ?Sized + io::Write>(&mut self, writer: &mut W, bracket: &[u8]) -> io::Result<()> {
        let pretty = self.pretty();
        self.open -= 1;
        if pretty && self.has_value {
            self.newline_indent(writer, self.open)?;
        }
        // The container just closed is a value of its parent.
        self.has_value = true;
        writer.write_all(bracket)
    }

    fn begin_element<W: ?Sized + io::Write>(
        &mut self,
        writer: &mut W,
        first: bool,
    ) -> io::Result<()> {
        if !first {
            writer.write_all(b",")?;
        }
        if self.pretty() { self.newline_indent(writer, self.open) } else { Ok(()) }
    }
}

impl serde_json::ser::Formatter for ShallowPretty {
    fn begin_array<W: ?Sized + io::Write>(&mut self, writer: &mut W) -> io::Result<()> {
        self.begin(writer, b"[")
    }

    fn end_array<W: ?Sized + io::Write>(&mut self, writer: &mut W) -> io::Result<()> {
        self.end(writer, b"]")
    }

    fn begin_array_value<W: ?Sized + io::Write>(
        &mut self,
        writer: &mut W,
        first: bool,
    ) -> io::Result<()> {
        self.begin_element(writer, first)
    }

    fn end_array_value<W: ?Sized + io::Write>(&mut self, _writer: &mut W) -> io::Result<()> {
        self.has_value = true;
        Ok(())
    }

    fn begin_object<W: ?Sized + io::Write>(&mut self, writer: &mut W) -> io::Result<()> {
        self.begin(writer, b"{")
    }

    fn end_object<W: ?Sized + io::Write>(&mut self, writer: &mut W) -> io::Result<()> {
        self.end(writer, b"}")
    }

    fn begin_object_key<W: ?Sized + io::Write>(
        &mut self,
        writer: &mut W,
        first: bool,
    ) -> io::Result<()> {
        self.begin_element(writer, first)
    }

    fn begin_object_value<W: ?Sized + io::Write>(&mut self, writer: &mut W) -> io::Result<()> {
        writer.write_all(if self.pretty() { b": " } else { b":" })
    }

    fn end_object_value<W: ?Sized + io::Write>(&mut self, _writer: &mut W) -> io::Result<()> {
        self.has_value = true;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::ShallowPretty;

    fn layout(value: &serde_json::Value, depth: usize) -> String {
        let mut out = Vec::new();
        let mut serializer =
            serde_json::Serializer::with_formatter(&mut out, ShallowPretty::new(depth));
        serde::Serialize::serialize(value, &mut serializer).expect("serialises");
        String::from_utf8(out).expect("UTF-8")
    }

    #[test]
    fn indents_down_to_the_depth_and_is_compact_below() {
        let value =
            serde_json::json!({ "config": { "waypoints": 10 }, "counts": [[1, 2], [3], []] });
        assert_eq!(
            layout(&value, 2),
            "{\n  \"config\": {\n    \"waypoints\": 10\n  },\n  \"counts\": [\n    [1,2],\n    [3],\n    []\n  ]\n}"
        );
        assert_eq!(layout(&value, 0), serde_json::to_string(&value).expect("json"));
        assert_eq!(layout(&value, 9), serde_json::to_string_pretty(&value).expect("json"));
        assert_eq!(layout(&serde_json::json!({}), 2), "{}");
    }
}
