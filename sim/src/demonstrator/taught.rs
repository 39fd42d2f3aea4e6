//! A taught skill's script: the setup and the moves of a teaching file ([`Teaching`]) performed
//! for one demonstration.

use nalgebra::Vector3;

use super::Script;
use super::expected_effect::ExpectedEffect;
use super::setup::{place_end_effector, random_start};
use super::teach_file::{
    Amount, Expected, PointFrame, Setup, StartName, StartSpec, Step, Teaching,
};
use super::teacher::{Move, Teacher, perform};
use crate::command::Command;
use crate::error::Error;
use crate::object::ObjectId;
use crate::perturbation::{Perturbation, Placement};
use crate::scene::Scene;
use crate::world::World;

/// Demonstration `index` of `teaching`: its variant's setup done in `world`, its moves drawn.
pub(super) fn script(
    scene: &Scene,
    teaching: &Teaching,
    index: usize,
    world: &mut World,
    teacher: &mut Teacher,
) -> Result<Script, Error> {
    let variant = &teaching.variants[index % teaching.variants.len()];
    let failed = |reason: String| Error::DemonstrationFailed {
        skill: teaching.skill.clone(),
        index,
        reason,
    };
    let reference = variant.reference;
    for step in &variant.setup {
        match *step {
            Setup::Hold(object, off) => {
                let off = draw_point(teacher, off);
                hold(world, teacher, object, off).map_err(failed)?;
            }
            Setup::PutOnto(object, onto) => {
                world.apply(&Perturbation::MoveObject { object, to: Placement::Onto(onto) });
            }
            Setup::PutAt(object, [x, y]) => {
                let (x, y) = (draw(teacher, x), draw(teacher, y));
                let to = Placement::At(nalgebra::Vector2::new(x, y));
                world.apply(&Perturbation::MoveObject { object, to });
            }
            Setup::Switch(stove, lit) => {
                world.apply(&Perturbation::SwitchStove { stove, lit });
            }
            Setup::Wait(seconds) => {
                let openness = world.end_effector().openness();
                for _ in 0..(seconds / world.time_step()).ceil() as usize {
                    world.step(&Command::hold(openness));
                }
            }
            Setup::Start(spec) => {
                let at = match spec {
                    StartSpec::Named(StartName::Random) => random_start(scene, teacher),
                    StartSpec::At(p) => draw_point(teacher, p),
                    StartSpec::Above { above } => {
                        top_of(world, reference) + draw_point(teacher, above)
                    }
                    StartSpec::Lift { lift } => {
                        world.end_effector().position()
                            + Vector3::new(0.0, 0.0, draw(teacher, lift))
                    }
                };
                place_end_effector(world, at);
            }
        }
    }
    // The aim is drawn at the first point, after its coordinates (the order the teaching
    // file's documentation gives, which the built-in press script also follows).
    let mut aim: Option<Vector3<f64>> = None;
    let mut openness = world.end_effector().openness();
    let mut moves = Vec::with_capacity(teaching.steps.len());
    for step in &teaching.steps {
        match *step {
            Step::To { point, from, jitter, openness: o } => {
                let offset = draw_point(teacher, point);
                let aim = *aim.get_or_insert_with(|| {
                    teaching.aim.map_or_else(Vector3::zeros, |a| {
                        let scale = draw(teacher, a);
                        teacher.jitter(scale)
                    })
                });
                let own = jitter.map_or_else(Vector3::zeros, |j| {
                    let scale = draw(teacher, j);
                    teacher.jitter(scale)
                });
                let origin = match from {
                    PointFrame::Top => top_of(world, reference),
                    PointFrame::Centre => world.object(reference).centre(),
                    PointFrame::Base => world.object(reference).position(),
                    // Checked when the file was read: the reference is a container.
                    PointFrame::Handle => world.object(reference).handle().unwrap_or_default(),
                    PointFrame::HeldBase => {
                        let Some(held) = world.end_effector().attached() else {
                            return Err(failed(
                                "a move is `from: held_base`, but the setup leaves nothing held"
                                    .to_owned(),
                            ));
                        };
                        let ee = world.end_effector().position();
                        top_of(world, reference) + (ee - world.object(held).position())
                    }
                    PointFrame::World => Vector3::zeros(),
                };
                openness = o.unwrap_or(openness);
                moves.push(Move::To(origin + offset + aim + own, openness));
            }
            Step::Dwell { seconds, openness: o } => {
                openness = o.unwrap_or(openness);
                moves.push(Move::Dwell(draw(teacher, seconds), openness));
            }
        }
    }
    let expected = match variant.expect {
        Expected::Holding(food) => ExpectedEffect::Holding(food),
        Expected::RestsOn(object, on) => ExpectedEffect::RestsIn(object, on),
        Expected::Toggled(stove) => {
            ExpectedEffect::Toggled(Some(stove), Some(world.object(stove).is_lit()))
        }
    };
    let held = if variant.setup.iter().any(|s| matches!(s, Setup::Hold(..))) {
        world.end_effector().attached()
    } else {
        None
    };
    Ok(Script {
        reference,
        reference_point: teaching.reference_point,
        held,
        moves,
        expected,
        effect: variant.effect.clone(),
    })
}

/// The unrecorded grasp of a setup's `hold`: the end-effector at the food's centre (a
/// container's handle) shifted by `off`, the gripper open, then closing there.
fn hold(
    world: &mut World,
    teacher: &mut Teacher,
    food: ObjectId,
    off: Vector3<f64>,
) -> Result<(), String> {
    if world.end_effector().attached() == Some(food) {
        return Ok(());
    }
    let open = [Move::Dwell(0.25, 100.0)];
    perform(world, teacher, &open, None);
    let object = world.object(food);
    let at = object.handle().unwrap_or_else(|| object.centre());
    place_end_effector(world, at + off);
    perform(world, teacher, &[Move::Dwell(0.4, 0.0)], None);
    if world.end_effector().attached() == Some(food) {
        Ok(())
    } else {
        Err(format!("the setup's hold did not take hold of {}", world.object(food).name()))
    }
}

/// The centre of `id`'s top face.
fn top_of(world: &World, id: ObjectId) -> Vector3<f64> {
    let o = world.object(id);
    Vector3::new(o.position().x, o.position().y, o.top())
}

/// One draw of `amount`.
fn draw(teacher: &mut Teacher, amount: Amount) -> f64 {
    match amount {
        Amount::Fixed(v) => v,
        Amount::Range([low, high]) => teacher.uniform(low, high),
    }
}

/// The three coordinates, drawn in order.
fn draw_point(teacher: &mut Teacher, p: [Amount; 3]) -> Vector3<f64> {
    let x = draw(teacher, p[0]);
    let y = draw(teacher, p[1]);
    let z = draw(teacher, p[2]);
    Vector3::new(x, y, z)
}
