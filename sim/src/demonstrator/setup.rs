//! The unrecorded setup before a demonstration: finding its objects, placing the end-effector,
//! preparing the food; and the scene's safe travel height.

use nalgebra::Vector3;

use super::demo_skill::{DemoSkill, Vessel};
use super::teacher::Teacher;
use crate::command::Command;
use crate::error::Error;
use crate::object::{Kind, ObjectId, Support};
use crate::perturbation::{Perturbation, Placement};
use crate::scene::Scene;
use crate::world::World;

/// The object named `name`, which the skill needs.
pub(super) fn need(scene: &Scene, skill: DemoSkill, name: &str) -> Result<ObjectId, Error> {
    scene.object_id(name).ok_or_else(|| Error::Demonstrator {
        skill: skill.name(),
        scene: scene.name().to_owned(),
        reason: format!("the scene has no object `{name}`"),
    })
}

/// The scene's first object of `kind`, which the skill needs.
pub(super) fn need_kind(scene: &Scene, skill: DemoSkill, kind: Kind) -> Result<ObjectId, Error> {
    scene.objects().iter().position(|o| o.kind() == kind).map(|i| ObjectId(i as u16)).ok_or_else(
        || Error::Demonstrator {
            skill: skill.name(),
            scene: scene.name().to_owned(),
            reason: format!("the scene has no {}", kind.as_str()),
        },
    )
}

/// A start pose drawn uniformly in the scene's start region.
pub(super) fn random_start(scene: &Scene, teacher: &mut Teacher) -> Vector3<f64> {
    let r = scene.start_region();
    Vector3::new(
        teacher.uniform(r.min[0], r.max[0]),
        teacher.uniform(r.min[1], r.max[1]),
        teacher.uniform(r.min[2], r.max[2]),
    )
}

/// Moves the end-effector to `p` without recording (the setup before a demonstration).
pub(super) fn place_end_effector(world: &mut World, p: Vector3<f64>) {
    let by = p - world.end_effector().position();
    world.apply(&Perturbation::DisplaceEndEffector { by });
}

/// Puts the food in `container` at the temperature the variant needs: cold in the dish with the
/// stove off; hot in the pan (heated there on the lit stove, unrecorded).
pub(super) fn prepare_food(
    world: &mut World,
    scene: &Scene,
    skill: DemoSkill,
    food: ObjectId,
    container: ObjectId,
    vessel: Vessel,
) -> Result<(), Error> {
    if !world.rests_on(food, container) {
        world.apply(&Perturbation::MoveObject { object: food, to: Placement::Onto(container) });
    }
    if vessel == Vessel::Pan {
        let stove = stove_under(world, container).ok_or_else(|| Error::Demonstrator {
            skill: skill.name(),
            scene: scene.name().to_owned(),
            reason: format!("`{}` stands on no stove", world.object(container).name()),
        })?;
        world.apply(&Perturbation::SwitchStove { stove, lit: true });
        let heat = scene.heat();
        let steps = ((heat.warm_after + heat.hot_after) / world.time_step()).ceil() as usize + 2;
        let openness = world.end_effector().openness();
        for _ in 0..steps {
            world.step(&Command::hold(openness));
        }
    }
    Ok(())
}

/// The stove `container` stands on, if any.
pub(super) fn stove_under(world: &World, container: ObjectId) -> Option<ObjectId> {
    match world.object(container).support() {
        Support::Object(s) if world.object(s).kind() == Kind::Stove => Some(s),
        _ => None,
    }
}

/// The highest rim, block or wall top in the scene.
pub(super) fn safe_height(world: &World) -> f64 {
    world
        .objects()
        .iter()
        .filter(|o| o.kind() != Kind::Food)
        .map(|o| o.top())
        .fold(world.table().top, f64::max)
}
