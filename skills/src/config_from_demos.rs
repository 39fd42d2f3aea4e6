//! The parts of a [`SkillConfig`] that demonstrations imply when the caller does not give them:
//! the reference object (the only object they record) and the conditioning states (every state
//! they record).

use crate::Error;
use crate::config::{SkillConfig, SkillConfigBuilder};
use crate::demonstration::Demonstration;

/// The object name under which a demonstration records the skill's reference object when its
/// samples also record other objects: the simulator's demonstrator writes `/objects/target` beside
/// every object of the scene, and a user's recordings may do the same.
pub const REFERENCE_OBJECT: &str = "target";

/// The reference object of `demos`: [`REFERENCE_OBJECT`] when their first samples record it,
/// else the only object they record.
///
/// # Errors
/// [`Error::NoReferenceObject`] when they record none, [`Error::AmbiguousReference`] (with the
/// sorted names) when they record several and none is [`REFERENCE_OBJECT`].
///
/// ```
/// let demos = skills::synthetic::grasp_demos(2, 1);
/// assert_eq!(skills::config_from_demos::reference_object(&demos)?, "croissant");
/// # Ok::<(), skills::Error>(())
/// ```
pub fn reference_object(demos: &[Demonstration]) -> Result<String, Error> {
    let objects = reference_candidates(demos);
    if objects.iter().any(|o| o == REFERENCE_OBJECT) {
        return Ok(REFERENCE_OBJECT.to_owned());
    }
    match <[String; 1]>::try_from(objects) {
        Ok([only]) => Ok(only),
        Err(objects) if objects.is_empty() => Err(Error::NoReferenceObject),
        Err(objects) => Err(Error::AmbiguousReference { objects }),
    }
}

/// A reference object given for demonstrations that end in no consistent place relative to it,
/// while they do relative to another object: probably the wrong object (a static stove named
/// where the demonstrations grasp a croissant that is somewhere else each time).
#[derive(Debug, Clone, PartialEq)]
pub struct ReferenceDoubt {
    /// The object given.
    pub given: String,
    /// How far the demonstrations' final relation states to it scatter, metres (RMS about their
    /// mean, within each effect).
    pub given_spread: f64,
    /// The object they end most consistently relative to.
    pub likely: String,
    /// Its spread, metres.
    pub likely_spread: f64,
}

impl std::fmt::Display for ReferenceDoubt {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "the demonstrations end {:.1} cm apart relative to `{}` but {:.1} cm apart relative to \
             `{}`: the skill's reference is probably `{}`",
            self.given_spread * 100.0,
            self.given,
            self.likely_spread * 100.0,
            self.likely,
            self.likely
        )
    }
}

/// Checks `reference` against what the demonstrations show: a skill's relation state is measured
/// to the object the demonstrations interact with, so their final relation states to it agree
/// (within an effect) wherever the object stood. `Some` when they scatter by more than 2 cm and
/// more than twice as much as relative to another recorded object; `None` when `reference` fits,
/// or when the demonstrations cannot tell (fewer than two per effect, one object).
///
/// ```
/// let demos = skills::synthetic::grasp_demos(4, 1);
/// assert_eq!(skills::config_from_demos::check_reference(&demos, "croissant"), None);
/// ```
pub fn check_reference(demos: &[Demonstration], reference: &str) -> Option<ReferenceDoubt> {
    let spread = |object: &str| final_relation_spread(demos, object);
    let given_spread = spread(reference)?;
    let (likely, likely_spread) = reference_candidates(demos)
        .into_iter()
        .filter(|o| o != reference)
        .filter_map(|o| spread(&o).map(|s| (o, s)))
        .min_by(|a, b| a.1.total_cmp(&b.1))?;
    (given_spread > 0.02 && given_spread > 2.0 * likely_spread).then(|| ReferenceDoubt {
        given: reference.to_owned(),
        given_spread,
        likely,
        likely_spread,
    })
}

/// Every object the first samples record, sorted, without repeats.
fn reference_candidates(demos: &[Demonstration]) -> Vec<String> {
    let mut objects: Vec<String> = demos.iter().flat_map(Demonstration::object_names).collect();
    objects.sort();
    objects.dedup();
    objects
}

/// RMS distance of the final relation states (end-effector minus `object`) from their mean,
/// within each effect, over the effects with at least two demonstrations recording `object`.
fn final_relation_spread(demos: &[Demonstration], object: &str) -> Option<f64> {
    let mut by_effect: std::collections::BTreeMap<&str, Vec<nalgebra::Vector3<f64>>> =
        std::collections::BTreeMap::new();
    for demo in demos {
        let last = demo.samples.last()?;
        if let Some(position) = last.objects.get(object) {
            by_effect.entry(&demo.effect).or_default().push(last.end_effector - position);
        }
    }
    let (mut sum, mut count) = (0.0, 0usize);
    for relations in by_effect.values().filter(|r| r.len() >= 2) {
        let mean = relations.iter().sum::<nalgebra::Vector3<f64>>() / relations.len() as f64;
        sum += relations.iter().map(|r| (r - mean).norm_squared()).sum::<f64>();
        count += relations.len();
    }
    (count > 0).then(|| (sum / count as f64).sqrt())
}

/// Every high-level state the first samples of `demos` record, sorted, without repeats.
pub fn recorded_states(demos: &[Demonstration]) -> Vec<String> {
    let mut states: Vec<String> = demos.iter().flat_map(Demonstration::state_names).collect();
    states.sort();
    states.dedup();
    states
}

impl SkillConfig {
    /// A builder for learning from `demos`: the reference object is `reference`, else the only
    /// object the demonstrations record ([`reference_object`]); the states are `states`, else
    /// every state they record ([`recorded_states`]). The other parameters keep their defaults
    /// until set.
    ///
    /// # Errors
    /// As [`reference_object`] when no reference is given.
    ///
    /// ```
    /// let demos = skills::synthetic::grasp_demos(2, 1);
    /// let config = skills::SkillConfig::builder_for_demos(&demos, None, None)?.waypoints(8).build()?;
    /// assert_eq!(config.reference, "croissant");
    /// assert_eq!(config.states, ["grasped"]);
    /// # Ok::<(), skills::Error>(())
    /// ```
    pub fn builder_for_demos(
        demos: &[Demonstration],
        reference: Option<&str>,
        states: Option<&[String]>,
    ) -> Result<SkillConfigBuilder, Error> {
        let reference = match reference {
            Some(name) => name.to_owned(),
            None => reference_object(demos)?,
        };
        let states = match states {
            Some(states) => states.to_vec(),
            None => recorded_states(demos),
        };
        Ok(SkillConfig::builder(reference).states(states))
    }
}
