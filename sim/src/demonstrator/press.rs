//! The press script: from the start region over the button, down through half its travel,
//! dwell, up (alternately switching its stove on and off).

use nalgebra::Vector3;

use super::expected_effect::ExpectedEffect;
use super::setup::{need_kind, place_end_effector, random_start};
use super::teacher::{Move, Teacher};
use super::{DemoContext, Script};
use crate::error::Error;
use crate::object::Kind;
use crate::perturbation::Perturbation;
use crate::shape::Shape;
use crate::world::World;

/// Demonstration `context.index` of `press`: odd indices light the stove first, so that the
/// press switches it off.
pub(super) fn script(
    context: &DemoContext<'_>,
    world: &mut World,
    teacher: &mut Teacher,
) -> Result<Script, Error> {
    let (scene, index) = (context.scene, context.index);
    let button = need_kind(scene, context.skill, Kind::Button)?;
    let b = world.object(button).clone();
    let Shape::Button { travel, .. } = *b.shape() else {
        return Err(context.failed("the button has no button shape".to_owned()));
    };
    let stove = b.controls().first().copied();
    if !index.is_multiple_of(2)
        && let Some(stove) = stove
    {
        world.apply(&Perturbation::SwitchStove { stove, lit: true });
    }
    let (xy, top) = (b.position().xy(), b.top());
    let r = world.robot().radius;
    place_end_effector(world, random_start(scene, teacher));
    let above = teacher.uniform(0.07, 0.11);
    let j = teacher.jitter(0.004);
    let at = Vector3::new(xy.x, xy.y, 0.0) + j;
    let moves = vec![
        Move::To(at + Vector3::new(0.0, 0.0, top + above), 100.0),
        Move::To(at + Vector3::new(0.0, 0.0, top - travel - 0.006 + r), 100.0),
        Move::Dwell(teacher.uniform(0.15, 0.3), 100.0),
        Move::To(at + Vector3::new(0.0, 0.0, top + teacher.uniform(0.08, 0.12)), 100.0),
    ];
    let lit_before = stove.map(|s| world.object(s).is_lit());
    Ok(Script {
        reference: button,
        moves,
        expected: ExpectedEffect::Toggled(stove, lit_before),
        effect: "pressed".to_owned(),
    })
}
