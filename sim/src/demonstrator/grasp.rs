//! The grasp script: from the start region over the food, down onto it, close, lift.

use nalgebra::Vector3;

use super::demo_skill::Vessel;
use super::expected_effect::ExpectedEffect;
use super::setup::{need, need_kind, place_end_effector, prepare_food, random_start};
use super::teacher::{Move, Teacher};
use super::{DemoContext, Script};
use crate::error::Error;
use crate::object::{Kind, ObjectId};
use crate::reference_point::ReferencePoint;
use crate::world::World;

/// Demonstration `context.index` of `grasp`: from the dish (food cold) on even indices and from
/// the pan (food heated there) on odd ones, unless `vessel` fixes it.
pub(super) fn script(
    context: &DemoContext<'_>,
    vessel: Option<Vessel>,
    world: &mut World,
    teacher: &mut Teacher,
) -> Result<Script, Error> {
    let (scene, skill, index) = (context.scene, context.skill, context.index);
    let vessel = vessel.unwrap_or(if index.is_multiple_of(2) { Vessel::Dish } else { Vessel::Pan });
    let food = need_kind(scene, skill, Kind::Food)?;
    let container = need(scene, skill, vessel.name())?;
    prepare_food(world, scene, skill, food, container, vessel)?;
    place_end_effector(world, random_start(scene, teacher));
    let moves = grasp_moves(world, teacher, food);
    Ok(Script {
        reference_point: ReferencePoint::Base,
        held: None,
        reference: food,
        moves,
        expected: ExpectedEffect::Holding(food),
        effect: format!("from-{}", vessel.name()),
    })
}

/// Over the food (a via-point about 1.5 cm off), down onto its centre, close, lift 12–18 cm.
pub(super) fn grasp_moves(world: &World, teacher: &mut Teacher, food: ObjectId) -> Vec<Move> {
    let c = world.object(food).centre();
    let j = teacher.jitter(0.006);
    let via = teacher.jitter(0.015);
    let above = teacher.uniform(0.09, 0.14);
    let lift = teacher.uniform(0.12, 0.18);
    vec![
        Move::To(c + via + Vector3::new(0.0, 0.0, above), 100.0),
        Move::To(c + j, 100.0),
        Move::Dwell(teacher.uniform(0.3, 0.45), 0.0),
        Move::To(c + j + Vector3::new(0.0, 0.0, lift), 0.0),
    ]
}
