//! The place of a YAML node by its path, asked of the parser.
//!
//! serde's visitors see no places, but the parser stamps every error a visitor returns with the
//! place of the node being visited. So the path is walked with a visitor that returns an error
//! at the node wanted (or, when the text has no such node, at the deepest one it has), and the
//! error's place is the answer. It costs one parse, and is only asked when an error is reported.

use std::fmt;

use serde::de::{
    DeserializeSeed, Deserializer, Error as _, IgnoredAny, MapAccess, SeqAccess, Visitor,
};

use crate::Place;

/// One step of a path into a YAML document.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Step<'a> {
    /// The value of a mapping's key.
    Key(&'a str),
    /// A mapping's key itself (as the last step: where `name:` is written).
    KeyName(&'a str),
    /// An element of a sequence, from 0.
    Index(usize),
}

/// The place where the node at `path` of `text` starts: a scalar's first character, a flow
/// collection's bracket, a block mapping's first key, a block sequence's first `-`. When the
/// text has no such node, the place of the deepest node on the path it has (the document for
/// an empty path). `None` when the text does not parse as far as the path.
pub fn locate(text: &str, path: &[Step<'_>]) -> Option<Place> {
    let error = Finder { path }.deserialize(serde_yaml::Deserializer::from_str(text)).err()?;
    let l = error.location()?;
    Some(Place { line: l.line(), column: l.column(), offset: l.index().min(text.len()) })
}

/// Walks `path`; always ends in an error, placed by the parser.
struct Finder<'p, 'a> {
    path: &'p [Step<'a>],
}

const HERE: &str = "the node looked for";

impl<'de> DeserializeSeed<'de> for Finder<'_, '_> {
    type Value = ();

    fn deserialize<D: Deserializer<'de>>(self, deserializer: D) -> Result<(), D::Error> {
        deserializer.deserialize_any(self)
    }
}

impl<'de> Visitor<'de> for Finder<'_, '_> {
    type Value = ();

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(HERE)
    }

    // Any other node (a scalar, or the end of the path at a collection) errors with the
    // visitor's default `invalid type`, which the parser places at the node.

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<(), A::Error> {
        let (wanted, stop_at_key, rest) = match self.path.split_first() {
            Some((Step::Key(k), rest)) => (*k, false, rest),
            Some((Step::KeyName(k), rest)) => (*k, true, rest),
            _ => return Err(A::Error::custom(HERE)),
        };
        let seed = KeySeed { stop_at: stop_at_key.then_some(wanted) };
        while let Some(key) = map.next_key_seed(seed)? {
            if key == wanted {
                return map.next_value_seed(Finder { path: rest });
            }
            map.next_value::<IgnoredAny>()?;
        }
        Err(A::Error::custom(HERE))
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<(), A::Error> {
        let Some((Step::Index(wanted), rest)) = self.path.split_first() else {
            return Err(A::Error::custom(HERE));
        };
        for _ in 0..*wanted {
            if seq.next_element::<IgnoredAny>()?.is_none() {
                return Err(A::Error::custom(HERE));
            }
        }
        match seq.next_element_seed(Finder { path: rest })? {
            Some(()) | None => Err(A::Error::custom(HERE)),
        }
    }
}

/// Reads a mapping key as text, whatever scalar it is (`3:` is the key `3`); errors at the key
/// `stop_at` (so that the parser places the error there).
#[derive(Clone, Copy)]
struct KeySeed<'a> {
    stop_at: Option<&'a str>,
}

impl<'de> DeserializeSeed<'de> for KeySeed<'_> {
    type Value = String;

    fn deserialize<D: Deserializer<'de>>(self, deserializer: D) -> Result<String, D::Error> {
        deserializer.deserialize_str(self)
    }
}

impl<'de> Visitor<'de> for KeySeed<'_> {
    type Value = String;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a mapping key")
    }

    fn visit_str<E: serde::de::Error>(self, key: &str) -> Result<String, E> {
        if self.stop_at == Some(key) { Err(E::custom(HERE)) } else { Ok(key.to_owned()) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SCENE: &str = "\
name: k
robot:
  start: [0.4, 0.1]
  reach: 0.95
objects:
  - name: stove
    at: [0.6, 0.3]
  - {name: button, controls: [stove]}
";

    fn at(path: &[Step<'_>]) -> (usize, usize) {
        let place = locate(SCENE, path).expect("parses");
        (place.line, place.column)
    }

    #[test]
    fn nodes_are_placed_in_block_and_flow_style() {
        use Step::{Index, Key, KeyName};
        assert_eq!(at(&[Key("robot"), Key("reach")]), (4, 10));
        assert_eq!(at(&[Key("robot")]), (3, 3), "a block mapping starts at its first key");
        assert_eq!(at(&[Key("objects"), Index(1)]), (8, 5), "a flow mapping at its brace");
        assert_eq!(at(&[Key("objects"), Index(1), Key("controls"), Index(0)]), (8, 31));
        assert_eq!(at(&[Key("objects"), Index(0), Key("at"), Index(1)]), (7, 15));
        assert_eq!(at(&[Key("robot"), KeyName("reach")]), (4, 3), "the key itself");
        assert_eq!(at(&[Key("objects"), Index(1), KeyName("controls")]), (8, 20));
    }

    #[test]
    fn a_path_the_text_lacks_gives_its_deepest_node() {
        use Step::{Index, Key};
        assert_eq!(at(&[Key("robot"), Key("colour")]), (3, 3));
        assert_eq!(at(&[Key("objects"), Index(7), Key("name")]), (6, 3));
        assert_eq!(at(&[Key("name"), Key("deeper")]), (1, 7));
    }

    #[test]
    fn a_key_that_repeats_deeper_is_not_confused_with_the_one_asked() {
        let text = "a:\n  name: inner\nname: outer\n";
        assert_eq!(locate(text, &[Step::Key("name")]).map(|p| p.line), Some(3));
    }
}
