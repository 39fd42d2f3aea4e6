//! The trait every perception rule implements, built-in or custom.

use std::fmt::Debug;

use crate::snapshot::Snapshot;

/// Decides whether one ground atom holds in an observed world.
///
/// The executor calls [`Perceive::holds`] for every candidate argument tuple of the predicate the
/// rule is registered for (tuples built from the problem's objects of the predicate's parameter
/// types), every control cycle, so an implementation should be cheap and must be deterministic.
/// An object missing from the snapshot makes the atom false, not an error: the scene was checked
/// against the problem before the run.
///
/// A custom rule for a predicate the built-ins cannot express (say, `(upright ?cup)` from an
/// orientation sensor) is registered with [`crate::perception::PerceptionBuilder::rule`]:
///
/// ```
/// use executor::{perception::Perceive, snapshot::Snapshot};
///
/// /// `(high ?o)`: the object's base is more than 10 cm above the table.
/// #[derive(Debug)]
/// struct High;
///
/// impl Perceive for High {
///     fn holds(&self, args: &[String], world: &Snapshot) -> bool {
///         args.first().and_then(|o| world.object(o)).is_some_and(|o| o.position.z > 0.10)
///     }
/// }
/// ```
pub trait Perceive: Debug + Send + Sync {
    /// Whether `predicate(args…)` holds in `world`.
    fn holds(&self, args: &[String], world: &Snapshot) -> bool;
}
