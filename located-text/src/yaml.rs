//! YAML into serde types, with the parser's place on every error.

use serde::de::DeserializeOwned;

use crate::Place;

/// What kind of YAML error.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum YamlErrorKind {
    /// Flow collections nest deeper than [`yaml_nesting::MAX_DEPTH`]: refused before parsing,
    /// which would take time quadratic in the depth.
    TooDeep,
    /// The text is not YAML, or does not fit the type (unknown key, wrong type, a value the
    /// type's own checks refuse).
    Parse,
}

/// A YAML text that does not parse into its type. Its message names no file (each caller's
/// error does) and no place (in [`YamlError::place`], unknown when its line is 0).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{message}")]
pub struct YamlError {
    /// Where.
    pub place: Place,
    /// What is wrong: the parser's message without the location it appends for this place (a
    /// different place it names, where a sequence began say, is kept).
    pub message: String,
    /// Which kind of error.
    pub kind: YamlErrorKind,
}

/// Parses `text` as `T`.
///
/// # Errors
/// [`YamlError`] at its place.
pub fn from_yaml<T: DeserializeOwned>(text: &str) -> Result<T, YamlError> {
    from_yaml_with(text, |deserializer| T::deserialize(deserializer))
}

/// Parses `text` with `deserialize` (say, `serde_yaml::with::singleton_map_recursive::deserialize`).
///
/// # Errors
/// [`YamlError`] at its place.
pub fn from_yaml_with<T>(
    text: &str,
    deserialize: impl FnOnce(serde_yaml::Deserializer<'_>) -> Result<T, serde_yaml::Error>,
) -> Result<T, YamlError> {
    if let Err(deep) = yaml_nesting::check(text, yaml_nesting::MAX_DEPTH) {
        return Err(YamlError {
            place: Place { line: deep.line, column: deep.column, offset: deep.offset },
            message: deep.to_string(),
            kind: YamlErrorKind::TooDeep,
        });
    }
    deserialize(serde_yaml::Deserializer::from_str(text)).map_err(|e| located(text, &e))
}

/// A parser error with its place.
pub(crate) fn located(text: &str, error: &serde_yaml::Error) -> YamlError {
    let message = error.to_string();
    // The parser knows the place of most errors; for some scanner errors it is only in the
    // message ("at line 4 column 1"), so it is read from there.
    let place = match error.location() {
        Some(l) if l.index() > 0 || !message.contains(" line ") => {
            Some(Place { line: l.line(), column: l.column(), offset: l.index().min(text.len()) })
        }
        _ => place_in_message(text, &message),
    };
    let place = place.unwrap_or_default();
    let message = message
        .strip_suffix(&format!(" at line {} column {}", place.line, place.column))
        .map_or(message.clone(), str::to_owned);
    YamlError { place, message, kind: YamlErrorKind::Parse }
}

/// The place of the first `line L column C` in a parser message.
fn place_in_message(text: &str, message: &str) -> Option<Place> {
    let rest = &message[message.find("line ")? + 5..];
    let (line, rest) = rest.split_once(' ')?;
    let line: usize = line.parse().ok()?;
    let column: usize =
        rest.strip_prefix("column ")?.split(|c: char| !c.is_ascii_digit()).next()?.parse().ok()?;
    Place::at(text, line, column)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)] // read by the parser only
    struct Scene {
        name: String,
        objects: Vec<Object>,
    }

    #[derive(Debug, serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Object {
        name: String,
        at: [f64; 2],
    }

    #[test]
    fn type_errors_are_placed_without_the_location_repeated() {
        let text = "name: k\nobjects:\n  - name: a\n    at: [1, x]\n";
        let err = from_yaml::<Scene>(text).expect_err("x is no number");
        assert_eq!((err.place.line, err.place.column), (4, 13));
        assert_eq!(&text[err.place.offset..err.place.offset + 1], "x");
        assert!(!err.message.contains("line 4"), "{}", err.message);
        assert!(err.message.contains("invalid type"), "{}", err.message);
        assert_eq!(err.kind, YamlErrorKind::Parse);
    }

    #[test]
    fn scanner_errors_are_placed_from_the_message() {
        let text = "name: k\nobjects: [\n  {name: a\n";
        let err = from_yaml::<Scene>(text).expect_err("unclosed");
        assert!(err.place.is_known(), "{err:?}");
        assert!(err.place.line >= 3, "{err:?}");
    }

    #[test]
    fn deep_nesting_is_refused_before_parsing() {
        let text = format!("name: {}{}\n", "[".repeat(200), "]".repeat(200));
        let err = from_yaml::<Scene>(&text).expect_err("too deep");
        assert_eq!(err.kind, YamlErrorKind::TooDeep);
        assert_eq!((err.place.line, err.place.column), (1, 135));
    }
}
