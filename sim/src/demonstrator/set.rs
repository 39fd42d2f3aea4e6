//! The set script: from the start region over to beyond the block's side at a safe height, then
//! a straight glide down to that side at push height.

use nalgebra::{Vector2, Vector3};

use super::block::{free_cell, half_extent, push_height, teaching_block};
use super::demo_skill::Direction;
use super::expected_effect::ExpectedEffect;
use super::setup::{place_end_effector, random_start, safe_height};
use super::teacher::{Move, Teacher};
use super::{DemoContext, Script};
use crate::error::Error;
use crate::object::ObjectId;
use crate::perturbation::{Perturbation, Placement};
use crate::reference_point::ReferencePoint;
use crate::world::World;

/// Demonstration `context.index` of `set-<side>`, the block in a free cell of the grid.
pub(super) fn script(
    context: &DemoContext<'_>,
    direction: Direction,
    world: &mut World,
    teacher: &mut Teacher,
) -> Result<Script, Error> {
    let (scene, skill, index) = (context.scene, context.skill, context.index);
    let block = teaching_block(scene, skill, index)?;
    let cell = free_cell(world, scene, skill, block, direction, teacher, false)?;
    world.apply(&Perturbation::MoveObject { object: block, to: Placement::At(cell) });
    place_end_effector(world, random_start(scene, teacher));
    let (side, height) = side_point(world, block, direction.unit(), teacher);
    let u = Vector3::new(direction.unit().x, direction.unit().y, 0.0);
    // Over to 6–10 cm beyond the side at a safe height, then down a straight glide to
    // the side at push height: the hand is never over the block below its top, comes
    // in along the axis the push will follow, and never sweeps the walls (lower than
    // push height).
    let out = side + u * teacher.uniform(0.06, 0.10);
    let safe = safe_height(world) + teacher.uniform(0.03, 0.06);
    let start = world.end_effector().position();
    let moves = vec![
        Move::To(Vector3::new(start.x, start.y, start.z.max(safe)), 100.0),
        Move::To(Vector3::new(out.x, out.y, safe), 100.0),
        Move::To(Vector3::new(side.x, side.y, height), 100.0),
    ];
    let before = world.object(block).position();
    Ok(Script {
        reference_point: ReferencePoint::Base,
        held: None,
        reference: block,
        moves,
        expected: ExpectedEffect::AtSide(block, before, Vector3::new(side.x, side.y, height)),
        effect: format!("at-{}", direction.side_name()),
    })
}

/// The point at the block's side along `u`, 1–2.5 cm clear of it and up to 5 mm off its axis,
/// at push height; and that height.
fn side_point(
    world: &World,
    block: ObjectId,
    u: Vector2<f64>,
    teacher: &mut Teacher,
) -> (Vector3<f64>, f64) {
    let o = world.object(block);
    let gap = teacher.uniform(0.01, 0.025);
    let d = half_extent(world, block, u) + world.robot().radius + gap;
    let height = push_height(world, block);
    let xy = o.position().xy() + u * d + Vector2::new(-u.y, u.x) * teacher.uniform(-0.005, 0.005);
    (Vector3::new(xy.x, xy.y, height), height)
}
