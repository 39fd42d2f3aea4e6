//! The geometry the push and set scripts share: which block a demonstration uses, a free cell
//! for it, its extent and the height it is pushed at.

use nalgebra::{Vector2, Vector3};

use super::demo_skill::{DemoSkill, Direction};
use super::setup::need_kind;
use super::teacher::Teacher;
use crate::error::Error;
use crate::object::{Kind, Object, ObjectId};
use crate::scene::Scene;
use crate::shape::Footprint;
use crate::world::World;

/// Half the block's extent along `u` (a unit axis).
pub(super) fn half_extent(world: &World, block: ObjectId, u: Vector2<f64>) -> f64 {
    match world.object(block).shape().footprint() {
        Footprint::Circle(r) => r,
        Footprint::Rect(h) => (h.x * u.x).abs() + (h.y * u.y).abs(),
    }
}

/// The height the end-effector pushes a block at: 4 cm above its base, or 2 cm below its top
/// for a lower block (low enough to push it, high enough to pass over a maze's 2 cm walls).
pub(super) fn push_height(world: &World, block: ObjectId) -> f64 {
    let o = world.object(block);
    let h = o.shape().height();
    o.position().z + (h - 0.02).min(0.04).max(h * 0.4)
}

/// The block a maze demonstration uses: in a scene with several blocks (the teaching scene,
/// with both mazes' objects parked beside the grid) they take turns by demonstration index.
pub(super) fn teaching_block(
    scene: &Scene,
    skill: DemoSkill,
    index: usize,
) -> Result<ObjectId, Error> {
    let blocks: Vec<ObjectId> = scene
        .objects()
        .iter()
        .enumerate()
        .filter(|(_, o)| o.kind() == Kind::Block)
        .map(|(i, _)| ObjectId(i as u16))
        .collect();
    match blocks.len() {
        0 => need_kind(scene, skill, Kind::Block),
        n => Ok(blocks[index % n]),
    }
}

/// A cell centre (or, without a grid, the block's own place) where the block can be pushed one
/// cell along `direction` (`push`) or the end-effector set at that side (`set`): no wall in the
/// way, the side and the end reachable.
pub(super) fn free_cell(
    world: &World,
    scene: &Scene,
    skill: DemoSkill,
    block: ObjectId,
    direction: Direction,
    teacher: &mut Teacher,
    push: bool,
) -> Result<Vector2<f64>, Error> {
    let Some(grid) = scene.grid() else {
        return Ok(world.object(block).position().xy());
    };
    let u = direction.unit();
    let walls: Vec<&Object> = world.objects().iter().filter(|o| o.kind() == Kind::Wall).collect();
    // A wall in the block's way, and a wall in the end-effector's way at push height (a maze's
    // low walls pass under it).
    let blocked = |p: Vector2<f64>| {
        walls.iter().any(|w| w.shape().footprint().contains(p - w.position().xy()))
    };
    let ee_bottom = push_height(world, block) - world.robot().radius;
    let ee_blocked = |p: Vector2<f64>| {
        walls
            .iter()
            .any(|w| w.top() > ee_bottom && w.shape().footprint().contains(p - w.position().xy()))
    };
    let shoulder = Vector3::from(world.robot().shoulder);
    let reach = world.robot().reach - 0.03;
    let mut candidates = Vec::new();
    for r in 0..grid.rows {
        for c in 0..grid.columns {
            let centre = grid.centre(r, c);
            // The side the end-effector works from: behind the block for a push, at it for a set.
            let side = if push { -u } else { u };
            let boundary = centre + side * (grid.cell / 2.0);
            // The end-effector's way in, at the side (it may come down beyond the grid).
            let mut ok = !ee_blocked(boundary);
            if push {
                let next = centre + u * grid.cell;
                ok &= grid.cell_of(Vector3::new(next.x, next.y, 0.0)).is_some()
                    && !blocked(centre + u * (grid.cell / 2.0));
            }
            let side_xy = centre + side * 0.09;
            ok &= (Vector3::new(side_xy.x, side_xy.y, 0.03) - shoulder).norm() < reach;
            if push {
                let end = centre + u * (grid.cell - 0.09);
                ok &= (Vector3::new(end.x, end.y, 0.03) - shoulder).norm() < reach;
            }
            if ok {
                candidates.push(centre);
            }
        }
    }
    if candidates.is_empty() {
        return Err(Error::Demonstrator {
            skill: skill.name(),
            scene: scene.name().to_owned(),
            reason: "no cell of the grid leaves room for it".to_owned(),
        });
    }
    let k = teacher.index_below(candidates.len());
    Ok(candidates[k])
}
