//! A ground action as plans name it: the action's name and its object arguments, `(name a b)`.

use std::fmt;

use serde::Serialize;

/// A ground action by name: what a plan step, a line of an IPC plan file and the executor's
/// current step have in common. It names an operator without belonging to one task, so it
/// survives grounding again (the executor replans in new tasks and looks it up by name with
/// [`Task::find_operator`](crate::Task::find_operator)).
///
/// ```
/// use planner::ground_action::GroundAction;
/// let action = GroundAction::parse("(Press-On button stove4)").expect("an action");
/// assert_eq!(action, GroundAction::new("press-on", &["button", "stove4"]));
/// assert_eq!(action.to_string(), "(press-on button stove4)");
/// // Unbalanced or nested parentheses are not an action.
/// assert_eq!(GroundAction::parse("(press-on button stove4"), None);
/// assert_eq!(GroundAction::parse("press-on button stove4)"), None);
/// assert_eq!(GroundAction::parse("(press-on (button) stove4)"), None);
/// ```
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
pub struct GroundAction {
    /// The action's name (lower case).
    pub name: String,
    /// Its arguments, object names (lower case).
    pub args: Vec<String>,
}

impl GroundAction {
    /// `(name args...)`; names are lower-cased, as PDDL is case-insensitive.
    pub fn new<S: AsRef<str>>(name: &str, args: &[S]) -> Self {
        Self {
            name: name.to_lowercase(),
            args: args.iter().map(|a| a.as_ref().to_lowercase()).collect(),
        }
    }

    /// Parses `(name a b)` or `name a b`, case-insensitively, as
    /// [`GroundAtom::parse`](crate::task::GroundAtom::parse) does; `None` for anything else.
    pub fn parse(text: &str) -> Option<Self> {
        let (name, args) = parse_call(text)?;
        Some(Self { name, args })
    }
}

impl fmt::Display for GroundAction {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_call(f, &self.name, &self.args)
    }
}

/// Splits `(head a b)` or `head a b` into lower-cased words; `None` without a head, with nested
/// parentheses or with an opening one unclosed. Shared by ground atoms and ground actions, which
/// are written alike.
pub(crate) fn parse_call(text: &str) -> Option<(String, Vec<String>)> {
    let inner = text.trim();
    let inner = match inner.strip_prefix('(') {
        Some(rest) => rest.strip_suffix(')')?,
        None => inner,
    };
    let mut words = inner.split_whitespace().map(str::to_lowercase);
    let head = words.next()?;
    let args: Vec<String> = words.collect();
    if head.contains(['(', ')']) || args.iter().any(|a| a.contains(['(', ')'])) {
        return None;
    }
    Some((head, args))
}

/// Writes `(head a b)`.
pub(crate) fn write_call(f: &mut impl fmt::Write, head: &str, args: &[String]) -> fmt::Result {
    write!(f, "({head}")?;
    for arg in args {
        write!(f, " {arg}")?;
    }
    f.write_str(")")
}
