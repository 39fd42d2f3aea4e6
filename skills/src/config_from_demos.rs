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
/// assert_eq!(skills::reference_object(&demos)?, "croissant");
/// # Ok::<(), skills::Error>(())
/// ```
pub fn reference_object(demos: &[Demonstration]) -> Result<String, Error> {
    let mut objects: Vec<String> = demos.iter().flat_map(Demonstration::object_names).collect();
    objects.sort();
    objects.dedup();
    if objects.iter().any(|o| o == REFERENCE_OBJECT) {
        return Ok(REFERENCE_OBJECT.to_owned());
    }
    match <[String; 1]>::try_from(objects) {
        Ok([only]) => Ok(only),
        Err(objects) if objects.is_empty() => Err(Error::NoReferenceObject),
        Err(objects) => Err(Error::AmbiguousReference { objects }),
    }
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
