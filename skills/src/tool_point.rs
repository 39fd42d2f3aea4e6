//! The tool point: a point rigidly attached to the end-effector, from which a skill may measure
//! its relation state instead of from the end-effector itself.
//!
//! A skill that carries an object (a pan by its handle) and puts it somewhere must bring the
//! *object* to its place, not the hand: where the hand ends relative to the stove depends on
//! where the object was taken (the handle points towards the robot from wherever the pan stood),
//! so demonstrations measured from the hand end in scattered relations and the networks average
//! them into a place above the stove that none of them reached. Measured from the carried
//! object they all end at the same relation. The tool point is the carried object's recorded
//! position at the demonstration's start, carried along with the end-effector afterwards: it
//! is where the object is while it is held and goes on moving with the hand after the release,
//! so the relation state stays a function of the hand's motion (the movements the networks
//! learn are end-effector displacements either way).
//!
//! Demonstrations record the carried object as [`TOOL_OBJECT`] (`/objects/held`), as they
//! record the reference as `target`; at run time the executor measures the same offset when
//! the action starts (see `SkillConfig::tool`).

use nalgebra::Vector3;

use crate::Error;
use crate::demonstration::Demonstration;

/// The object name under which a demonstration records the object the end-effector holds when
/// it starts, for skills that measure their relation from it ([`crate::SkillConfig::tool`]).
pub const TOOL_OBJECT: &str = "held";

/// The offset from the end-effector to the tool point of `demo`: the position of object `tool`
/// at its first sample less the end-effector's.
///
/// # Errors
/// [`Error::MissingObject`] when the first sample does not record `tool`.
///
/// ```
/// use nalgebra::Vector3;
/// let mut demo = skills::synthetic::grasp_demos(1, 1).remove(0);
/// for s in &mut demo.samples {
///     s.objects.insert("held".into(), s.end_effector + Vector3::new(0.1, 0.0, -0.02));
/// }
/// let offset = skills::tool_point::tool_offset(&demo, "held")?;
/// assert!((offset - Vector3::new(0.1, 0.0, -0.02)).norm() < 1e-12);
/// # Ok::<(), skills::Error>(())
/// ```
pub fn tool_offset(demo: &Demonstration, tool: &str) -> Result<Vector3<f64>, Error> {
    let first = demo
        .samples
        .first()
        .ok_or_else(|| Error::TooFewSamples { origin: demo.origin().to_owned(), count: 0 })?;
    let held = first.objects.get(tool).ok_or_else(|| Error::MissingObject {
        origin: demo.origin().to_owned(),
        index: 0,
        object: tool.to_owned(),
    })?;
    Ok(held - first.end_effector)
}

/// `demo` with every end-effector position moved to the tool point: the end-effector plus
/// [`tool_offset`]. Times, openness, objects and states are unchanged, and so is the origin.
///
/// # Errors
/// As [`tool_offset`].
pub fn from_tool_point(demo: &Demonstration, tool: &str) -> Result<Demonstration, Error> {
    let offset = tool_offset(demo, tool)?;
    let mut shifted = demo.clone();
    for sample in &mut shifted.samples {
        sample.end_effector += offset;
    }
    Ok(shifted)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_tool_point_follows_the_end_effector_at_the_first_samples_offset() {
        let mut demo = crate::synthetic::grasp_demos(1, 3).remove(0);
        let offset = Vector3::new(-0.12, 0.01, -0.05);
        let first_ee = demo.samples[0].end_effector;
        for s in &mut demo.samples {
            // Held at the start, left behind after: the offset is the first sample's only.
            s.objects.insert(TOOL_OBJECT.into(), first_ee + offset);
        }
        let shifted = from_tool_point(&demo, TOOL_OBJECT).unwrap();
        for (a, b) in demo.samples.iter().zip(&shifted.samples) {
            assert!((b.end_effector - a.end_effector - offset).norm() < 1e-12);
            assert_eq!(a.objects, b.objects);
        }
    }

    #[test]
    fn a_demonstration_without_the_tool_object_names_it() {
        let demo = crate::synthetic::grasp_demos(1, 3).remove(0);
        let err = tool_offset(&demo, TOOL_OBJECT).unwrap_err();
        assert!(
            matches!(&err, Error::MissingObject { index: 0, object, .. } if object == "held"),
            "{err}"
        );
    }
}
