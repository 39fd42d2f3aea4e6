//! The push script: from where a set leaves the hand, line up with the block's centre just short
//! of it, push straight through one cell (or 15 cm), ease off.

use nalgebra::Vector3;

use super::block::{free_cell, half_extent, push_height, teaching_block};
use super::demo_skill::Direction;
use super::expected_effect::ExpectedEffect;
use super::setup::place_end_effector;
use super::teacher::{Move, Teacher};
use super::{DemoContext, Script};
use crate::error::Error;
use crate::perturbation::{Perturbation, Placement};
use crate::reference_point::ReferencePoint;
use crate::world::World;

/// Demonstration `context.index` of `push-<direction>`, the block in a free cell of the grid.
pub(super) fn script(
    context: &DemoContext<'_>,
    direction: Direction,
    world: &mut World,
    teacher: &mut Teacher,
) -> Result<Script, Error> {
    let (scene, skill, index) = (context.scene, context.skill, context.index);
    let block = teaching_block(scene, skill, index)?;
    let distance = scene.grid().map_or(0.15, |g| g.cell);
    let cell = free_cell(world, scene, skill, block, direction, teacher, true)?;
    world.apply(&Perturbation::MoveObject { object: block, to: Placement::At(cell) });
    let centre = world.object(block).position();
    let u2 = direction.unit();
    let u = Vector3::new(u2.x, u2.y, 0.0);
    let across = Vector3::new(-u2.y, u2.x, 0.0);
    let height = push_height(world, block);
    // The end-effector's centre when its face touches the block.
    let contact = half_extent(world, block, u2) + world.robot().radius;
    // The hand starts where a set leaves it, never exactly: 0.5–3 cm short of the
    // block, up to 1.5 cm off its axis, ±0.5 cm in height. The person first lines the
    // hand up with the block's centre, just short of it, then pushes straight through,
    // then eases off.
    let gap = teacher.uniform(0.005, 0.03);
    let start = Vector3::new(centre.x, centre.y, height) - u * (contact + gap)
        + across * teacher.uniform(-0.015, 0.015)
        + Vector3::new(0.0, 0.0, teacher.uniform(-0.005, 0.005));
    place_end_effector(world, start);
    let short = teacher.uniform(0.002, 0.006);
    let line = Vector3::new(centre.x, centre.y, height) - u * (contact + short);
    let amount = distance + teacher.uniform(-0.004, 0.004);
    let end = line + u * (short + amount);
    let moves = vec![
        Move::Dwell(teacher.uniform(0.1, 0.3), 100.0),
        Move::To(line, 100.0),
        Move::To(end, 100.0),
        Move::To(end - u * teacher.uniform(0.005, 0.015), 100.0),
    ];
    let before = world.object(block).position();
    Ok(Script {
        reference_point: ReferencePoint::Base,
        held: None,
        reference: block,
        moves,
        expected: ExpectedEffect::Moved(block, before, direction.unit() * amount),
        effect: format!("pushed-{}", direction.name()),
    })
}
