//! The release script: after an unrecorded grasp, lift clear of the rims, over the container,
//! down, open, up.

use nalgebra::Vector3;

use super::demo_skill::Vessel;
use super::expected_effect::ExpectedEffect;
use super::grasp::grasp_moves;
use super::setup::{
    need, need_kind, place_end_effector, prepare_food, random_start, safe_height, stove_under,
};
use super::teacher::{Move, Teacher, perform};
use super::{DemoContext, Script};
use crate::error::Error;
use crate::object::{Kind, ObjectId};
use crate::perturbation::Perturbation;
use crate::reference_point::ReferencePoint;
use crate::world::World;

/// Demonstration `context.index` of `release`: into the pan (food cold, from the dish) on even
/// indices and into the dish (food hot, from the pan) on odd ones, unless `vessel` fixes it.
pub(super) fn script(
    context: &DemoContext<'_>,
    vessel: Option<Vessel>,
    world: &mut World,
    teacher: &mut Teacher,
) -> Result<Script, Error> {
    let (scene, skill, index) = (context.scene, context.skill, context.index);
    let vessel = vessel.unwrap_or(if index.is_multiple_of(2) { Vessel::Pan } else { Vessel::Dish });
    let food = need_kind(scene, skill, Kind::Food)?;
    let into = need(scene, skill, vessel.name())?;
    let from_vessel = match vessel {
        Vessel::Pan => Vessel::Dish,
        Vessel::Dish => Vessel::Pan,
    };
    let from = need(scene, skill, from_vessel.name())?;
    prepare_food(world, scene, skill, food, from, from_vessel)?;
    // The pan is preheated before anything goes into it (the PDDL's cookware rule).
    if let Some(stove) = stove_under(world, into) {
        world.apply(&Perturbation::SwitchStove { stove, lit: true });
    }
    // The grasp before the release, unrecorded.
    place_end_effector(world, random_start(scene, teacher));
    let grasp = grasp_moves(world, teacher, food);
    perform(world, teacher, &grasp, None);
    if world.end_effector().attached() != Some(food) {
        return Err(context.failed("the setup grasp did not take hold of the food".to_owned()));
    }
    let moves = release_moves(world, teacher, food, into);
    Ok(Script {
        reference_point: ReferencePoint::Base,
        held: None,
        reference: into,
        moves,
        expected: ExpectedEffect::RestsIn(food, into),
        effect: format!("into-{}", vessel.name()),
    })
}

/// Up 10–14 cm clear of the highest rim, over the container, down just above its floor, open,
/// up 10–15 cm.
fn release_moves(
    world: &World,
    teacher: &mut Teacher,
    food: ObjectId,
    into: ObjectId,
) -> Vec<Move> {
    let held = world.object(food);
    let offset = held.position() - world.end_effector().position();
    // The food's base 10 cm (or more) above the highest rim on the way.
    let clear = safe_height(world) + teacher.uniform(0.10, 0.14) - offset.z;
    let target = world.object(into);
    let floor = target.position().z + target.shape().support_height();
    let over = target.position() + teacher.jitter(0.008) - Vector3::new(offset.x, offset.y, 0.0);
    let drop = floor + teacher.uniform(0.008, 0.02) - offset.z;
    let start = world.end_effector().position();
    vec![
        Move::To(Vector3::new(start.x, start.y, start.z.max(clear)), 0.0),
        Move::To(Vector3::new(over.x, over.y, clear), 0.0),
        Move::To(Vector3::new(over.x, over.y, drop), 0.0),
        Move::Dwell(teacher.uniform(0.3, 0.45), 100.0),
        Move::To(Vector3::new(over.x, over.y, drop + teacher.uniform(0.10, 0.15)), 100.0),
    ]
}
