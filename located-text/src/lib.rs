#![warn(missing_docs)]
//! Reading the text files users write, so that every error has a place.
//!
//! - [`read`]: a file as UTF-8 text; invalid bytes are a [`ReadError::NotUtf8`] at the first bad
//!   byte's line, column and offset.
//! - [`from_yaml`]: YAML into a serde type, refused first when its flow collections nest too
//!   deeply ([`yaml_nesting`]); a [`YamlError`] has the parser's place and its message without
//!   the location the parser appends.
//! - [`locate`]: the place of a node of a parsed YAML text by its path (`objects[3].name`),
//!   asked of the parser itself: YAML values keep no spans after deserialising, and a text
//!   search for `key:` finds the wrong line as soon as a key repeats or the style is flow.
//!
//! Why a crate of its own: every crate that reads a user's file (planner's YAML domains, sim's
//! scenes and schedules, the executor's `skills.yaml` and `perception.yaml`, ros2's
//! `robot.yaml`, skills' CSV demonstrations) needs the same places, and they sit on different
//! layers (skills and planner depend on no other crate of the workspace). A crate below all of
//! them, depending on nothing of the workspace but [`yaml_nesting`], breaks no layering.
//!
//! ```
//! #[derive(Debug, serde::Deserialize)]
//! struct Robot { reach: f64 }
//! let err = located_text::from_yaml::<Robot>("reach: far\n").expect_err("not a number");
//! assert_eq!((err.place.line, err.place.column), (1, 8));
//! assert!(err.message.starts_with("reach: invalid type"), "{}", err.message);
//! ```

mod locate;
mod place;
mod text;
mod yaml;

pub use locate::{Step, locate};
pub use place::Place;
pub use text::{NotUtf8, ReadError, read, utf8};
pub use yaml::{YamlError, YamlErrorKind, from_yaml, from_yaml_with};
